# Tests of measure.
