# rubble_sampling — GF-discrepancy, Sobol, LHS, MCS (issue "Sampling"); no sources yet.
