"""The regrasp benchmark: its generated scenes (`scene_gen`) and the run over them (`benchmark`)."""
