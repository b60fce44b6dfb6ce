# Tests of setup.
