"""The FMU-facing side: loading the FMU (simulate) and driving it with the
harness's own co-simulation master on fmpy's FMU2Slave (profile_master), which
feeds the drive profiles exactly.

It never imports the reference solver (harness.reference).
"""
