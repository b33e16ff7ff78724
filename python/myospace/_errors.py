"""The exceptions of myospace (raised by the compiled part, myospace._myospace)."""


class InputError(ValueError):
    """Bad user input: a model, scenario or argument that myospace refuses.

    str(e) is the full message, "file:line: <element name="x">: what is wrong".
    Attributes:
      file    -- the file the bad input is in, or None when the message names none
      line    -- its 1-based line, or None when unknown
      message -- the message without the "file:line: " prefix
    """

    def __init__(self, what, file=None, line=None, message=None):
        super().__init__(what)
        self.file = file
        self.line = line
        self.message = what if message is None else message


class SimulationError(RuntimeError):
    """A numerical failure on valid input (an integrator flag, an equilibrium that does not
    converge). `trajectory` holds the rows up to the failure (a Trajectory with
    complete == False), or None when the run failed before its first row."""

    def __init__(self, message, trajectory=None):
        super().__init__(message)
        self.message = message
        self.trajectory = trajectory


class ConversionWarning(UserWarning):
    """Something a lenient conversion left out ("file:line: <element>: why")."""
