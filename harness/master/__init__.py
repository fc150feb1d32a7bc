"""The FMU-facing side: loading the FMU and driving it through fmpy.

It never imports the reference solver (harness.reference).
"""
