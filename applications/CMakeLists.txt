# Applications: one folder per solver.
