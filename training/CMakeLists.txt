# training: see README in this folder.
