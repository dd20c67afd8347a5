"""What the tests and the numerics report judge the core by, shipped with the package (as
numpy.testing is): the exact-arithmetic oracle of ray/triangle decisions (:mod:`.exact`)."""
