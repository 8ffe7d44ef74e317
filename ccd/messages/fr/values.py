"""Messages of ``values``, in French: every key starts with ``values.``.

The same keys as :mod:`ccd.messages.en.values`. A Python type (``list``, ``str``, …) keeps
its name, as code: « un objet list ».
"""

MESSAGES = {
    "values.nothing_returned": "None\u202f: rien n'a été renvoyé (avez-vous oublié l'instruction "
                               "`return`\u202f?)",
    "values.expected_shape": "{value}, alors que la forme attendue est {shape}",
    "values.not_finite": "un tableau qui contient NaN (pas un nombre) ou l'infini",
    "values.bool": "un objet bool\u202f: {value!r} (pas un nombre)",
    "values.expected_one_number": "{value}, alors qu'un seul nombre est attendu",
    "values.array_of_shape": "un tableau de forme {shape}",
    "values.sequence_of_shape": "un objet {kind} de forme {shape}",
    "values.number": "un nombre\u202f: {value!r}",
    "values.complex": "un nombre complexe {value!r}\u202f: il a une partie imaginaire, le cours "
                      "n'utilise que des nombres réels",
    "values.complex_scalar": "un nombre complexe\u202f: il a une partie imaginaire, le cours "
                             "n'utilise que des nombres réels",
    "values.complex_array": "un tableau de forme {shape} de nombres complexes\u202f: ils ont une "
                            "partie imaginaire, le cours n'utilise que des nombres réels",
    "values.not_numbers_scalar": "une valeur de type {dtype} (pas un nombre)",
    "values.not_numbers_array": "un tableau de forme {shape} de type {dtype} (pas des nombres)",
    "values.too_many": "un objet {kind} de {count} éléments (bien trop)",
    "values.ragged": "un objet {kind} dont les éléments n'ont pas tous la même forme",
    "values.kind_text": "un objet {kind}\u202f: {text}",
    "values.kind": "un objet {kind}",
    "values.not_a_number": "{what} (pas un nombre)",
}
