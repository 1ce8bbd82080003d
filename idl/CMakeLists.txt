# idl: see README.md
