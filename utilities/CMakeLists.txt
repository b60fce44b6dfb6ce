# Utilities: post-processing tools and benchmarks.
