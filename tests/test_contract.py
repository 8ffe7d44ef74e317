"""The contract, named once (ccd.contract): the checks, the points and the helpers follow it."""

from __future__ import annotations

import pytest

from ccd.checks import CHECKS
from ccd.checks.dependencies import HELPERS
from ccd.contract import CONTRACT
from ccd.course.markers import POINTS

NAMES = [f.name for f in CONTRACT]


@pytest.mark.parametrize("function", CONTRACT, ids=NAMES)
def test_each_function_of_the_contract_is_checked_on_calls_of_itself(function):
    cases = CHECKS[function.name]().cases
    assert cases and all(case.call.startswith(f"{function.name}(") for case in cases)


def test_the_checks_points_and_helpers_name_the_contracts_functions_in_its_order():
    assert list(CHECKS) == NAMES and list(POINTS) == NAMES
    assert set(HELPERS) <= set(NAMES) and {h for h, _ in HELPERS.values()} <= set(NAMES)

