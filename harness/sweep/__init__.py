"""Strategy sweeps: the grid of drive speeds and parameters (driver), where its
runs execute (cluster: in process, LocalCluster or a dask scheduler), the Pareto
front (pareto), the heat maps (maps) and the sweep's report section (report).
"""
