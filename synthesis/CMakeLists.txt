# synthesis: see README in this folder.
