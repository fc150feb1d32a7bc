"""TelescopicBeam harness: runs the FMU on its own master over fmpy, checks it against an independent reference."""
