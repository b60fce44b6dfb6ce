# Tests of applications.
