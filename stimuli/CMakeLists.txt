# stimuli: see README in this folder.
