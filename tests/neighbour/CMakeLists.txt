# Tests of neighbour.
