# libgaze: see README.md
