# analysis: see README in this folder.
