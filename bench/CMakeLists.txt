# Native benchmark tools (added by the solvers work).
