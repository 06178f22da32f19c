# experiment: see README in this folder.
