"""Run outputs: the HDF5 file (a contract other tools read) and its reader."""
