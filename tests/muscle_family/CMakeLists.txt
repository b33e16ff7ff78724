# A muscle family added in test code through the seam alone (lib/muscle/muscle_family.h):
# registered, read and written in the model file, checked by the Model, and run by the
# muscle numerics and a whole simulation. Its own executable: the family it registers
# would otherwise appear in other tests' lists of allowed family words.
# myospace_sim first: it puts the static SUNDIALS archives ahead of SimTK (DESIGN.md).
myospace_test(test_muscle_family SOURCES muscle_family_test.cpp DEPS myospace_sim myospace_io)
