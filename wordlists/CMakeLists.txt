# wordlists: see README in this folder.
