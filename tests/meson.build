# Test suite: see tests/README.md.  (Wired by the test owner.)
subdir('integration')
subdir('bench')
