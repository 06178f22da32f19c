# tests: see README in this folder.
