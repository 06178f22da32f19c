# render: see README in this folder.
