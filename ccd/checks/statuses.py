"""The statuses a check's report can have."""

PASSED = "passed"
FAILED = "failed"
NOT_IMPLEMENTED = "not_implemented"
UNKNOWN_FUNCTION = "unknown_function"
NOT_CALLABLE = "not_callable"
INTERNAL_ERROR = "internal_error"
