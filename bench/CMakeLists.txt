# bench: see README in this folder.
