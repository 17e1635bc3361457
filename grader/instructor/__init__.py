"""The instructor tools: batch grading, the cluster, archives, the gradebook, handouts, Gradescope."""
