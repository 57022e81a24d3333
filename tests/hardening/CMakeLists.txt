# Regression inputs of the fuzzers and the hostile-size tests (issue #7).
