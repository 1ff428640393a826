"""The avatar: a rigged glTF of the outfit, its viewer page and its turntable."""
