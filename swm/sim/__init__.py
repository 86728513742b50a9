"""The MuJoCo tabletop: scene construction, the environment and its policies."""
