# team: see README.md
