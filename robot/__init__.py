"""Robot-host processes: sim, estimation, control, perception, behavior execution, scene."""
