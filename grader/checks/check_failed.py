"""The one exception a property check raises when a submission breaks the contract."""


class CheckFailed(AssertionError):
    """A submitted class broke a property; ``message`` is the text the student sees.

    It is an AssertionError so hypothesis shrinks on it like on any failed assert. Any
    other exception coming out of a check is the student's code crashing, not this.
    """

    def __init__(self, message: str):
        super().__init__(message)
        self.message = message
