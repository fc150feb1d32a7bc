"""TelescopicBeam harness: runs the FMU through fmpy, checks it against an independent reference."""
