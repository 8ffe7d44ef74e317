"""benchmarks/class_capacity.py's pure parts: from the processes measured to one student's
figures, the requests and limits, the node's arithmetic and the ``--json`` keys (the
measuring itself starts servers and a browser: it is the benchmark's business)."""

import doctest

import pytest

from benchmarks import class_capacity as cc

KEYS = {"students", "rss_mb_per_student", "cpu_rest_percent_per_student",
        "cpu_no_view_percent_per_student", "cpu_playing_percent_per_student",
        "students_per_node"}


def process(role: str, rss: float, playing: float, resting: float, closed: float,
            pid: int) -> cc.Measured:
    """A measured process with these figures."""
    return cc.Measured(role, pid, rss, rss / 2,
                       {"playing": playing, "resting": resting, "closed": closed})


def measured(unseen_cpu: float = 0.1, hosting_cpu: float = 0.3) -> list[cc.Measured]:
    """A class of three: the viewed server and kernel, an idle server, two unseen kernels."""
    return [process("server A (viewed)", 160, 4.0, 0.4, 0.1, 1),
            process("server B (idle)", 150, 0.2, 0.2, 0.2, 2),
            process("server C (unseen kernels)", 170, hosting_cpu, hosting_cpu,
                    hosting_cpu, 3),
            process("kernel (viewed)", 150, 9.0, 0.3, 0.05, 4),
            process("kernel (unseen)", 140, unseen_cpu, unseen_cpu, unseen_cpu, 5),
            process("kernel (unseen)", 146, unseen_cpu, unseen_cpu, unseen_cpu, 6)]


def test_a_student_is_the_viewed_server_and_the_median_kernel():
    student = cc.student_cost(measured())
    assert student.rss_mb == pytest.approx(160 + 146)
    assert student.cpu_playing == pytest.approx(13.0)
    assert student.cpu_rest == pytest.approx(0.7)


def test_no_view_counts_the_larger_of_the_idle_server_and_the_hosting_share():
    assert cc.student_cost(measured(hosting_cpu=0.3)).cpu_no_view == pytest.approx(0.2 + 0.1)
    assert cc.student_cost(measured(hosting_cpu=1.0)).cpu_no_view == pytest.approx(0.5 + 0.1)


def test_requests_cover_the_footprint_with_a_step_of_headroom():
    resources = cc.Resources.for_student(cc.Student(306, 200, 0.7, 0.3, 13.0))
    assert resources.memory_request_mb == 384  # 306 + 64, up to a multiple of 64
    assert resources.memory_limit_mb == 2 * resources.memory_request_mb
    assert resources.cpu_request == pytest.approx(0.2)  # 0.13 + 0.05, up to 0.05


def test_a_node_holds_the_smaller_of_its_memory_and_cpu_bounds():
    node, resources = cc.Node(16, 64), cc.Resources(512, 1024, 0.1, 1.0)
    assert node.bounds(resources) == {"memory": 115, "cpu": 144}
    assert node.students(resources) == 115
    assert cc.Node(2, 64).students(resources) == 18


def test_the_json_object_has_the_promised_keys_and_says_whether_the_goal_is_met():
    out = cc.summary(cc.student_cost(measured()), cc.Node(16, 64), 3)
    assert KEYS <= out.keys() and out["students"] == 3
    assert out["goal_met"] is True
    slow = cc.summary(cc.Student(300, 200, 1.5, 0.3, 13.0), cc.Node(16, 64), 3)
    assert slow["goal_met"] is False


def test_the_module_examples_hold():
    assert doctest.testmod(cc).failed == 0


def test_the_plain_page_is_the_baseline_of_resting():
    class_ = measured()
    class_[0].cpu["plain"] = 0.3
    class_.append(cc.Measured("kernel (plain page)", 7, 100, 50, {"plain": 0.05}))
    student = cc.student_cost(class_)
    assert student.cpu_plain_page == pytest.approx(0.35)
    assert student.rss_mb == pytest.approx(160 + 146)  # the plain page's kernel is no student
    out = cc.summary(student, cc.Node(16, 64), 3)
    assert out["cpu_rest_scene_percent_per_student"] == pytest.approx(0.7 - 0.35)


def test_both_benchmarks_hold_the_keys_with_the_one_shared_stream():
    from benchmarks import held_keys, scene_speed

    assert doctest.testmod(held_keys).failed == 0
    for page_function in (cc.KEYS_HELD, scene_speed.FLOOD):
        assert held_keys.HOLD_KEYS in page_function
        assert page_function.count("KeyboardEvent") == 1  # no second copy of the stream
