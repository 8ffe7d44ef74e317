"""Messages of ``values``, in English: every key starts with ``values.``.

How :mod:`ccd.values` describes what a student's function returned, and why a value is
not read as real numbers.
"""

MESSAGES = {
    "values.nothing_returned": "None: nothing was returned (did you forget the `return` "
                               "statement?)",
    "values.expected_shape": "{value}, expected shape {shape}",
    "values.not_finite": "an array with NaN (not a number) or infinity in it",
    "values.bool": "a bool: {value!r} (not a number)",
    "values.expected_one_number": "{value}, expected one number",
    "values.array_of_shape": "an array of shape {shape}",
    "values.sequence_of_shape": "a {kind} of shape {shape}",
    "values.number": "a number: {value!r}",
    "values.complex": "a complex number {value!r}: it has an imaginary part, the course uses "
                      "real numbers only",
    "values.complex_scalar": "a number of complex numbers: it has an imaginary part, the course "
                             "uses real numbers only",
    "values.complex_array": "an array of shape {shape} of complex numbers: it has an imaginary "
                            "part, the course uses real numbers only",
    "values.not_numbers_scalar": "a number of {dtype} (not numbers)",
    "values.not_numbers_array": "an array of shape {shape} of {dtype} (not numbers)",
    "values.too_many": "a {kind} of {count} items (far too many)",
    "values.ragged": "a {kind} whose items have different shapes",
    "values.kind_text": "a {kind}: {text}",
    "values.kind": "a {kind}",
    "values.not_a_number": "{what} (not a number)",
}
