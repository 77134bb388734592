"""The 3D digital twin: MuJoCo rendering on its own thread, apart from the UI."""
