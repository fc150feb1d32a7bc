"""A coupled vehicle example: the FMU on a rigid chassis that rolls on its suspension.

chassis (the truck: parameters, its equations, the chassis-to-base kinematics and
the boom's loads on it), cosim (the fixed-step explicit exchange with the FMU
through fmpy), study (the Table 1 runs, a sweep strategy and the communication-
step study), figures and report (what results/report.md shows). docs/vehicle.md
derives the frame and the signs. It sits above the master (it drives the FMU)
and the paper (it runs Table 1), below the report.
"""
