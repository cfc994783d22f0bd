"""shapedsl eval: the paper's Table 1 and Table 3 metrics on held-out shapes."""
