"""Messages of ``checks``, in English: every key starts with ``checks.``.

The reports of ``check(f)`` (:mod:`ccd.checks`), their case labels, what the judges say was
expected and came back, the hints, and the guarded call's own words (:mod:`ccd.sandbox`).
Code is written between backquotes only where a number or a sign of code would read as
prose (the HTML report sets it as code, the plain text drops the backquotes), in both
languages. A key ending in ``_one`` is the form for a count of 1 (French needs it; English says the
same as the plural).
"""

MESSAGES = {
    # ------------------------------------------------------------ check(f) itself
    "checks.call.quoted": "check needs the function itself, without quotes: check({name}), "
                          "not check({quoted}).",
    "checks.call.not_callable": "check needs one of your functions, e.g. check(clock_inverse); "
                                "it got a {kind}, which cannot be called.",
    "checks.call.unknown": "There is no check for a function named {name!r}. The functions that "
                           "can be checked are: {names}. Keep the name given in the exercise.",
    "checks.call.internal_error": "The check of {function} itself failed ({error}, in {where}). "
                                  "This is a bug in the course, not in your code: please tell "
                                  "your teacher.",
    "checks.call.where": "{file}, line {line}",

    # ------------------------------------------------------------ the report
    "checks.headline.passed": "{function} passed all {total} checks.",
    "checks.headline.failed": "{function} failed {failed} of {total} checks.",
    "checks.headline.failed_one": "{function} failed {failed} of {total} checks.",
    "checks.headline.not_implemented": "{function} is not implemented yet: write the function in "
                                       "its cell, run that cell, then run this check again.",
    "checks.render.most_likely": "Most likely:",
    "checks.render.expected": "expected:",
    "checks.render.got": "got:",
    "checks.render.at_line": "at line {number}:",
    "checks.render.inside": "inside {function}, at line {number}:",
    "checks.render.hint": "hint: {text}",
    "checks.render.others_passed": "{count} other cases passed.",
    "checks.render.others_passed_one": "{count} other case passed.",
    "checks.render.more_failures": "… and {count} more failing cases, each with one of the "
                                   "mistakes shown above.",
    "checks.render.more_failures_one": "… and {count} more failing case, with one of the "
                                       "mistakes shown above.",
    "checks.render.more_failures_fold": "{count} more failing cases, each with one of the "
                                        "mistakes above (click to see them)",
    "checks.render.more_failures_fold_one": "{count} more failing case, with one of the "
                                            "mistakes above (click to see it)",
    "checks.render.column_input": "input",
    "checks.render.column_expected": "expected",
    "checks.render.column_got": "what came back",
    "checks.render.column_mistake": "likely mistake",
    "checks.render.same_as_main": "Same mistake as “Most likely” at the top.",
    "checks.render.passing": "{count} cases passed (click to see them)",
    "checks.render.passing_one": "{count} case passed (click to see it)",
    "checks.render.all_passing": "{count} cases, all passed (click to see them)",
    "checks.render.all_passing_one": "{count} case, passed (click to see it)",
    "checks.case.random": "random",

    # ------------------------------------------------------------ running the cases
    "checks.framework.raised": "an error: {exception}",
    "checks.framework.stopped_got": "no result: it was stopped, past its time limit",
    "checks.framework.unreadable_got": "a value the check could not read in time",
    "checks.framework.unreadable": "What your function returned could not be read.",
    "checks.framework.judge_failed": "the judge failed: {exception}",
    "checks.framework.stopped": "The check stopped after {ran} of {total} cases, because your "
                                "function ran too long.",
    "checks.framework.printed": "Your function printed text {count} times (hidden during the "
                                "check), the first time: {first!r}.",

    # ------------------------------------------------------------ exceptions (by code)
    "checks.errors.past_root": "The recursion went past the root: after turning q_0 (joint 0), "
                               "stop — there is no joint -1.",
    "checks.errors.endless_recursion": "The recursion never stops: the call for joint 0 must not "
                                       "call the function again.",
    "checks.errors.too_slow": "Your function ran longer than its time limit and was stopped: is "
                              "there a loop that never ends?",
    "checks.errors.nan_angle": "Your step passed an angle NaN (not a number) to "
                               "chain.rotate_around: check the angle function first, on zero and "
                               "parallel vectors.",
    "checks.errors.zero_axis": "Your step passed a zero axis to chain.rotate_around: a ∧ b is "
                               "zero when the vectors are parallel, so the rotation function must "
                               "still return a unit axis then.",
    "checks.errors.zero_division": "Division by zero: test for a zero vector (or x = 0) before "
                                   "you divide.",
    "checks.errors.exit": "Your function called sys.exit() (or raised SystemExit): a function "
                          "gives its result back to the one who called it, it never ends the "
                          "program.",
    "checks.errors.interrupted": "Your function raised KeyboardInterrupt itself: remove that "
                                 "raise.",
    "checks.errors.acos_domain": "math.acos got a number outside [-1, 1]: a cosine of "
                                 "`1.0000000000000002` from rounding? Bring it back into [-1, 1] "
                                 "before taking its acos.",
    "checks.errors.raised": "Your function raised {exception}{where}.",

    # ------------------------------------------------------------ shared judging
    "checks.judging.returned_none": "Your function returned {nothing}.",
    "checks.judging.wrong_type": "Return {wanted}; yours returned {got}.",
    "checks.judging.not_finite": "Your result contains NaN (not a number) or infinity: look for "
                                 "a division by zero, or acos of a number outside [-1, 1].",

    # ------------------------------------------------------------ clock_forward
    "checks.clock.note_2h15": "2:15, the minute hand along Ox (Figure 1)",
    "checks.clock.note_2h30": "2:30 (Figure 2)",
    "checks.clock.note_2h00": "2:00, the hand points up",
    "checks.clock.note_half_turn_back": "{time}: the hand turned back by half a turn",
    "checks.clock.note_domain_start": "θ = -2π, the start of the domain [-2π, 2π)",
    "checks.clock.forward_expected": "{point}, the point of the unit circle at θ from Ox",
    "checks.clock.forward_wanted": "an array of shape (2,): (x, y)",
    "checks.clock.forward.cos_sin_swapped": "x and y are swapped: the hand's end is "
                                            "(cos θ, sin θ), x = cos θ first.",
    "checks.clock.forward.clockwise": "Your hand turns clockwise: with θ > 0 it must turn "
                                      "counter-clockwise (y = +sin θ).",
    "checks.clock.forward.degrees": "Degrees and radians are mixed up: θ is in radians, and "
                                    "np.cos / np.sin take radians — no conversion is needed.",
    "checks.clock.forward.wrong_point": "This is not the point of the unit circle at angle θ "
                                        "from Ox.",

    # ------------------------------------------------------------ clock_inverse
    "checks.clock.note_set_2h30": "set the watch to 2:30 (Figure 2)",
    "checks.clock.note_y_zero": "{time}, y = 0: sgn(0) = 1",
    "checks.clock.note_half_way": "half-way between 2:15 and 2:30",
    "checks.clock.inverse_expected": "the angle θ in (-π, π] with (cos θ, sin θ) = {point}",
    "checks.clock.inverse_wanted": "one number, the angle θ",
    "checks.clock.inverse_got": "θ = {angle}, which points at {point}",
    "checks.clock.inverse.sign_reversed": "Your angle has the wrong sign: it turns the hand the "
                                          "other way (clockwise instead of counter-clockwise).",
    "checks.clock.inverse.half_circle": "For y < 0 your angle is positive: acos(x) alone only "
                                        "gives angles in [0, π], the upper half of the circle. "
                                        "Multiply it by sgn(y).",
    "checks.clock.inverse.degrees": "Your angle is in degrees: the course uses radians "
                                    "(np.arccos gives radians).",
    "checks.clock.inverse.atan_quadrant": "Your angle is off by π when x < 0: atan(y / x) cannot "
                                          "tell (x, y) from (-x, -y). The course's f⁻¹ uses "
                                          "acos(x) and the sign of y.",
    "checks.clock.inverse.arcsin_left_half": "Your angle is right for x > 0 but wrong for x < 0, "
                                             "the left half of the circle: there it points at "
                                             "(-x, y), the mirror image across Oy. arcsin(y) only "
                                             "gives angles in [-π/2, π/2], the right half of the "
                                             "circle. The course's f⁻¹ uses acos(x) and the sign "
                                             "of y.",
    "checks.clock.inverse.out_of_range": "Your angle points at the right place but is outside "
                                         "(-π, π]: the contract asks for the angle in (-π, π] "
                                         "(π is in, -π is not).",
    "checks.clock.inverse.sgn_zero": "For y = 0 the practical session's convention is "
                                     "sgn(0) = 1 (np.sign(0) is 0): clock_inverse(-1, 0) must be "
                                     "π, not -π, and clock_inverse(1, 0) must be 0.",
    "checks.clock.inverse.wrong_angle": "The hand at this angle does not point at (x, y).",

    # ------------------------------------------------------------ forward_kinematics_2d
    "checks.kinematics.note_clock_hand": "the clock hand at 2:30: a chain of one bar",
    "checks.kinematics.note_straight": "a straight chain along Ox",
    "checks.kinematics.note_four_bars": "a chain of four bars",
    "checks.kinematics.note_folded": "folded on itself: e back on q_0",
    "checks.kinematics.note_two_lengths": "two bars of different lengths",
    "checks.kinematics.expected": "{count} points q_0, …, e: {points}",
    "checks.kinematics.wanted": "an array of shape ({rows}, 2)",
    "checks.kinematics.value_and_array": "{value}: {array}",
    "checks.kinematics.fk.missing_root": "You returned n points, but a chain of n bars has n + 1 "
                                         "points: the root q_0 = (0, 0) first, then "
                                         "q_1 … q_{{n−1}}, then the effector e.",
    "checks.kinematics.fk.effector_only": "You returned only the effector e: return all n + 1 "
                                          "points q_0, …, e, one row each.",
    "checks.kinematics.fk.transposed": "Your array is transposed: one row per point, i.e. shape "
                                       "(n + 1, 2).",
    "checks.kinematics.fk.root_not_origin": "The first point must be the root q_0, at the origin "
                                            "(0, 0).",
    "checks.kinematics.fk.not_accumulated": "Each bar's direction was taken from Ox alone: θ_i "
                                            "is relative to the previous bar c_{{i−1}}, so bar "
                                            "c_i points at θ_0 + θ_1 + … + θ_i.",
    "checks.kinematics.fk.lengths_ignored": "Every bar has length 1 in your points: use the "
                                            "lengths.",
    "checks.kinematics.fk.cos_sin_swapped": "x and y are swapped: a bar at angle φ goes by "
                                            "(cos φ, sin φ).",
    "checks.kinematics.fk.clockwise": "Your chain turns clockwise: a positive θ turns "
                                      "counter-clockwise.",
    "checks.kinematics.fk.degrees": "Degrees and radians are mixed up: the θ_i are in radians, "
                                    "as np.cos takes them.",
    "checks.kinematics.wrong_shape": "Return an array of shape (n + 1, 2) = ({rows}, 2): one row "
                                     "(x, y) per point q_0, …, e; yours has shape {shape}.",
    "checks.kinematics.the_effector": "the effector e",
    "checks.kinematics.wrong_point": "The first wrong point is {name}: expected {expected}, "
                                     "yours is {yours}.",

    # ------------------------------------------------------------ compute_angle_2d
    "checks.angles.note_quarter_ccw": "a quarter turn counter-clockwise: π/2",
    "checks.angles.note_quarter_cw": "a quarter turn clockwise: a negative angle",
    "checks.angles.note_b_unit": "b of length 1",
    "checks.angles.note_length_5": "a and b of length 5",
    "checks.angles.note_same": "same direction: 0",
    "checks.angles.note_opposite_pi": "opposite: π",
    "checks.angles.note_opposite": "opposite",
    "checks.angles.note_below_pi": "just above -π: b just below the negative x-axis",
    "checks.angles.note_a_zero": "a is zero: 0",
    "checks.angles.note_b_zero": "b is zero: 0",
    "checks.angles.note_both_zero": "both zero: 0",
    "checks.angles.note_parallel_rounding": "parallel: rounding may give a cosine above 1",
    "checks.angles.expected_zero": "0 (a or b is the zero vector)",
    "checks.angles.expected": "an angle in (-π, π] that turns a onto b's direction {direction}",
    "checks.angles.wanted": "one number, the angle",
    "checks.angles.got": "{angle}, which turns a to the direction {direction}",
    "checks.angles.angle.unsigned": "Your angle is never negative: acos of the dot product gives "
                                    "the size of the angle but not its sign. The sign says which "
                                    "way to turn: a ∧ b = a_x b_y − a_y b_x > 0 means "
                                    "counter-clockwise.",
    "checks.angles.angle.sign_reversed": "Your angle has the wrong sign: it turns b onto a "
                                         "instead of a onto b.",
    "checks.angles.angle.degrees": "Your angle is in degrees: the course uses radians.",
    "checks.angles.angle.out_of_range": "Your angle turns a the right way but is outside "
                                        "(-π, π]: add or subtract 2π (e.g. 3π/2 is the same turn "
                                        "as -π/2).",
    "checks.angles.angle.zero_vector": "When a or b is the zero vector there is no direction to "
                                       "turn to: return 0.",
    "checks.angles.angle.nan_zero_vector": "Your angle is NaN for a zero vector (0 / 0): test "
                                           "whether a or b is zero first, and return 0 then.",
    "checks.angles.angle.rounding_past_one": "Your angle is NaN for (nearly) parallel vectors: a · "
                                             "b / (|a| |b|) came out as `1.0000000000000002` by "
                                             "rounding, and acos of a number > 1 is NaN. Bring the "
                                             "cosine back into [-1, 1] first.",
    "checks.angles.angle.not_normalised": "acos needs the cosine a · b / (|a| |b|): divide the "
                                          "dot product by the lengths of a and b (here they are "
                                          "not of length 1).",
    "checks.angles.angle.sign_of_zero": "For opposite vectors a ∧ b = 0, and np.sign(0) is 0, so "
                                        "your angle became 0. This is notebook 01's sgn again: "
                                        "there sgn(0) = 1, and so opposite vectors get π.",
    "checks.angles.angle.wrong_angle": "Turning a by your angle does not give b's direction.",

    # ------------------------------------------------------------ compute_rotation_3d
    "checks.angles.note_3d_quarter": "a quarter turn from Ox to Oy: u = a ∧ b = Oz",
    "checks.angles.note_a_length_2": "a of length 2",
    "checks.angles.note_parallel": "parallel: 0",
    "checks.angles.note_3d_opposite": "opposite: π about an axis ⟂ a",
    "checks.angles.note_opposite_oz": "opposite, along Oz",
    "checks.angles.note_nearly_opposite": "nearly opposite",
    "checks.angles.note_3d_a_zero": "a is zero: angle 0",
    "checks.angles.note_3d_b_zero": "b is zero",
    "checks.angles.note_3d_both_zero": "both zero",
    "checks.angles.note_3d_rounding": "parallel or opposite: rounding may pass ±1",
    "checks.angles.rotation_expected_zero": "angle 0 (a or b is the zero vector), with any unit "
                                            "axis",
    "checks.angles.rotation_expected_parallel": "angle 0 (a and b already point the same way), "
                                                "with any unit axis",
    "checks.angles.rotation_expected_opposite": "angle π about a unit axis perpendicular to a",
    "checks.angles.rotation_expected": "a unit axis u and an angle in [0, π] that turn a onto "
                                       "b's direction {direction}",
    "checks.angles.rotation_got": "axis {axis} (length {length}), angle {angle}",
    "checks.angles.rotation_got_turned": "axis {axis} (length {length}), angle {angle}, which "
                                         "turns a to the direction {direction}",
    "checks.angles.rotation_not_finite": "Your axis or angle is NaN (not a number): look for a "
                                         "division by zero, or acos of a number outside [-1, 1].",
    "checks.angles.rotation.wrong_return": "Return two values, the axis then the angle, the axis "
                                           "an array of shape (3,).",
    "checks.angles.rotation.swapped_return": "You returned the angle first: the contract asks for "
                                             "the axis, then the angle.",
    "checks.angles.rotation.axis_not_unit": "Your axis is not of length 1: divide a ∧ b by its "
                                            "length.",
    "checks.angles.rotation.axis_zero": "Your axis is the zero vector (a ∧ b = 0 when a and b "
                                        "are parallel or one is zero): return a unit axis anyway, "
                                        "any one will do when the angle is 0.",
    "checks.angles.rotation.axis_reversed": "Your rotation turns a away from b: the axis must be "
                                            "u = a ∧ b (right-hand rule), not b ∧ a.",
    "checks.angles.rotation.angle_out_of_range": "Your angle is outside [0, π]: if it is "
                                                 "negative, turn the axis around instead (the "
                                                 "same rotation).",
    "checks.angles.rotation.degrees": "Your angle is in degrees: the course uses radians.",
    "checks.angles.rotation.nan_parallel": "NaN for parallel or opposite vectors: a ∧ b is zero "
                                           "there, so dividing by its length gives 0 / 0. "
                                           "Parallel: return angle 0 with any unit axis. "
                                           "Opposite: angle π about any unit axis perpendicular "
                                           "to a.",
    "checks.angles.rotation.rounding_past_one": "NaN for (nearly) parallel vectors: a · b / (|a| "
                                                "|b|) came out as `1.0000000000000002` (or below "
                                                "-1) by rounding, and acos of it is NaN. Bring the "
                                                "cosine back into [-1, 1] first.",
    "checks.angles.rotation.nan_zero_vector": "NaN when a or b is the zero vector: test for it "
                                              "first and return angle 0 (with any unit axis).",
    "checks.angles.rotation.zero_vector": "When a or b is the zero vector there is nothing to "
                                          "align: the angle must be 0.",
    "checks.angles.rotation.opposite_axis": "For opposite vectors the angle π is right, but your "
                                            "axis is not perpendicular to a. Here a ∧ b is not "
                                            "exactly 0 but a rounding error (like `2e-15`), which "
                                            "has no reliable direction: a ∧ b counts as zero when "
                                            "it is tiny compared with ‖a‖ ‖b‖, and then any unit "
                                            "axis perpendicular to a will do.",
    "checks.angles.rotation.not_aligned": "Turning a about your axis by your angle does not give "
                                          "b's direction.",

    # ------------------------------------------------------------ ccd_step_2d, ccd_step_3d
    "checks.steps.note_straight_above": "a straight chain of 3 bars, the target above it",
    "checks.steps.note_bent_four": "a bent chain of four bars",
    "checks.steps.note_joint_one": "joint=1: only q_1 and q_0 turn",
    "checks.steps.note_clock_hand": "one bar, the clock hand: set it to 2:30",
    "checks.steps.note_target_on_q1": "the target on the joint q_1",
    "checks.steps.note_target_on_root": "the target on the root q_0",
    "checks.steps.note_effector_on_q1": "the effector on the joint q_1 (a folded chain)",
    "checks.steps.note_joint_one_folded": "joint=1 with the effector on q_1",
    "checks.steps.note_out_of_reach_stretch": "a target out of reach: the chain stretches toward "
                                              "it",
    "checks.steps.note_out_of_reach_behind": "a target out of reach, behind the root",
    "checks.steps.note_reached": "the target already reached",
    "checks.steps.note_folded_on_itself": "a chain folded on itself",
    "checks.steps.note_planar": "a planar chain, as in 2D",
    "checks.steps.note_straight_3d": "a straight chain, the target above",
    "checks.steps.note_along_oz": "the target moved along Oz (keys V and B)",
    "checks.steps.note_on_line": "out of reach, on the chain's line: nothing to turn",
    "checks.steps.note_behind_opposite": "out of reach, behind the root: opposite vectors",
    "checks.steps.note_joint_one_folded_3d": "joint=1 with the effector on q_1 (a folded chain)",
    "checks.steps.note_out_of_reach": "a target out of reach",
    "checks.steps.expected": "{order} turned once each, in this order; each turn about q_i makes "
                             "q_i p_e point toward q_i p_t",
    "checks.sweep_order.nothing": "nothing",
    "checks.sweep_order.more": ", … and {count} more",
    "checks.sweep_order.nothing_turned": "Your step turned no joint: call chain.rotate_around "
                                         "for each joint, from q_{joint} down to q_0.",
    "checks.sweep_order.joint_ignored": "Your step turned q_{first}, but joint={joint}: start at "
                                        "the joint you are given (it is not always n − 1).",
    "checks.sweep_order.same_joint_twice": "A joint turned more than once ({mine}): in one "
                                           "step, each of {wanted} turns exactly once.",
    "checks.sweep_order.from_root": "Your step goes from the root up ({mine}): CCD starts at "
                                    "the joint next to the effector and goes down to the root "
                                    "({wanted}).",
    "checks.sweep_order.wrong_order": "Your step turned {mine}; it should turn {wanted}, in this "
                                      "order, each once (a joint that needs no turn may be left "
                                      "out).",
    "checks.sweep_order.stopped_early": "Your step stopped before q_0 because the effector was "
                                        "close to the target: here a step always turns every "
                                        "joint down to q_0 (no ε test is needed: see the stop "
                                        "condition ε in notebook 03).",
    "checks.sweep_order.root_skipped": "The root q_0 never turned: the practical session's test "
                                       "stops one joint too early. The course turns q_0 too: the "
                                       "sweep goes on down to the root, joint 0 included.",
    "checks.sweep_order.missing_joints": "Your step turned only {mine}; it must go on down to "
                                         "q_0.",
    "checks.sweep_order.no_recursion": "Only q_{joint} turned: after it, the step must go on "
                                       "with the joint before it, and so on down to q_0.",
    "checks.steps.stale_effector": "Your angles were computed with the effector's position from "
                                   "before the step, but each turn moves e. Read chain.effector "
                                   "(and chain.joint(i)) again just before each rotation, not "
                                   "once before the loop.",
    "checks.steps.check_first": "(Check {function} first: check({function}).)",
    "checks.steps.wrong_sign": "Turning q_{i} moved the effector away from the target: the turn "
                               "goes the wrong way (it turns q_{i} p_t onto q_{i} p_e instead of "
                               "q_{i} p_e onto q_{i} p_t). {check_first}",
    "checks.steps.degrees": "The angle given to chain.rotate_around seems to be in degrees; it "
                            "takes radians.",
    "checks.steps.vector_reversed": "After turning q_{i}, q_{i} p_e points exactly away from the "
                                    "target: one of your vectors is reversed "
                                    "(q_{i} p_e = p_e − p_{i}, q_{i} p_t = p_t − p_{i}).",
    "checks.steps.vectors_from_origin": "Your angle for q_{i} was computed between the positions "
                                        "p_e and p_t (arrows from the origin), not between the "
                                        "vectors q_{i} p_e and q_{i} p_t (arrows from the "
                                        "joint).",
    "checks.steps.distance_increased": "Turning q_{i} moved the effector farther from the "
                                       "target: |p_e p_t| must never grow.",
    "checks.steps.not_aligned": "After turning q_{i}, q_{i} p_e does not point toward q_{i} p_t "
                                "(see what your step did). {check_first}",
    "checks.steps.none_turned": "no joint turned; |p_e p_t| stayed {distance}",
    "checks.steps.turned": "turned {turns}{more}; |p_e p_t|: {trail}",
    "checks.steps.turned_misaligned": "{described}; after turning q_{i}, q_{i} p_e points "
                                      "{effector} but q_{i} p_t points {target}",
    "checks.steps.more_turns": ", … ({count} turns in all)",
    "checks.steps.turn": "q_{joint} by {angle}",
    "checks.steps.turn_about": "q_{joint} by {angle} about {axis}",

    # ------------------------------------------------------------ what a step did to its chain
    "checks.evidence.moved_outside": "The chain moved without chain.rotate_around (or something "
                                     "of the chain was written to): move it only with "
                                     "chain.rotate_around.",
    "checks.evidence.target_changed": "Your step wrote into the target array t: leave it as it is. "
                                      "A subtraction in place (-=) on the target changes the "
                                      "target itself; a subtraction that makes a new array leaves "
                                      "it alone.",

    # ------------------------------------------------------------ ccd_step_2d_limited
    "checks.limits.note_straight": "a straight chain of 3 bars, each joint within ±π/4",
    "checks.limits.note_wide": "limits too wide to cut any turn: the step of ccd_step_2d",
    "checks.limits.note_behind": "a target behind the root: the limits stop the chain folding",
    "checks.limits.note_locked": "q_1 locked (lower[1] = upper[1] = 0)",
    "checks.limits.note_one_side": "limits on one side: it bends left only",
    "checks.limits.note_joint_one": "joint=1: only q_1 and q_0 turn",
    "checks.limits.note_root_limit": "the root q_0 within ±0.3: it stops at its limit",
    "checks.limits.note_target_on_q1": "the target on the joint q_1",
    "checks.limits.note_reached": "the target already reached",
    "checks.limits.limits_ignored": "q_{i} turned by the whole angle α, past its limits: the "
                                    "limits bound the joint's angle θ_{i} after the turn, so the "
                                    "turn must stop where θ_{i} reaches lower[{i}] or upper[{i}].",
    "checks.limits.limits_on_alpha": "Your limits cut the rotation α itself; they bound the angle "
                                     "θ_{i} of the joint after the turn: keep θ_{i} + α within the "
                                     "limits, then turn by its difference with θ_{i}.",
    "checks.limits.absolute_direction": "Your limits were applied to the direction of bar c_{i} "
                                        "measured from Ox (θ_0 + … + θ_{i}); they bound the "
                                        "relative angle θ_{i} = chain.thetas[{i}], measured from "
                                        "bar c_{i_1}.",
    "checks.limits.wrong_index": "At q_{i} you used the limits or the angle of another joint: "
                                 "use chain.thetas[i], lower[i] and upper[i] with the same i as "
                                 "the joint turned.",
    "checks.limits.degrees": "Angles and limits are in radians (chain.thetas, lower, upper, "
                             "chain.rotate_around): no conversion to degrees is needed.",
    "checks.limits.wrong_turn": "q_{i} did not turn to the angle the limits allow: clip(θ_{i} + α, "
                                "lower[{i}], upper[{i}]), or the allowed angle nearest the target, "
                                "where α turns q_{i} p_e toward q_{i} p_t and θ_{i} = "
                                "chain.thetas[{i}] before the turn (see what your step did).",
    "checks.limits.limits_changed": "Your step wrote into lower or upper: leave the limits as "
                                    "they are.",
    "checks.limits.none_turned": "no joint turned",
    "checks.limits.turned": "turned {turns}{more}; |p_e p_t|: {before} → {after}",
    "checks.limits.turn": "q_{joint} by {angle} (θ_{joint} then {theta})",
    "checks.limits.expected": "{order} turned once each, in this order; each q_i to clip(θ_i + α, "
                              "lower[i], upper[i]) or the allowed angle nearest the target, α "
                              "turning q_i p_e toward q_i p_t",

    # ------------------------------------------------------------ a step and its helper
    "checks.dependencies.not_defined": "is not defined (its cell has an error, or has not run)",
    "checks.dependencies.not_written": "is not written yet",
    "checks.dependencies.fails": "fails its own check (check({helper}) says why)",
    "checks.dependencies.fix_first": "Fix {helper} first: it {why}",
    "checks.dependencies.right_step": "Your {step} is right: with the course's {helper} in place "
                                      "of yours it passes every case. {fix_first}; until then "
                                      "your chain will not reach the target.",
    "checks.dependencies.check_again": "{fix_first}, then check {step} again.",

    # ------------------------------------------------------------ the guarded call (ccd.sandbox)
    "checks.sandbox.not_implemented": "{function} is not implemented yet: write it in its cell, "
                                      "run the cell, then try again.",
    "checks.sandbox.too_slow": "{function} ran longer than its time limit and was stopped (an "
                               "endless loop?){where}",
    "checks.sandbox.raised": "{function} raised {exception}{where}",
    "checks.sandbox.at_line": "at line {number}",
    "checks.sandbox.at_line_text": "at line {number}: {line}",
    "checks.sandbox.time_limit": "it ran past its time limit",
    "checks.sandbox.then_in": "(it was then running {function}, {where})",
    "checks.sandbox.raised_in": "(raised inside {function}, {where})",
    "checks.sandbox.message_not_shown": "<message not shown>",
    "checks.sandbox.more_characters": "{count} more characters",
    "checks.sandbox.your_function": "your function",
}
