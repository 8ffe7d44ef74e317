"""The kinematic chain of the course, in 2D or 3D (pure numpy, nothing drawn).

A chain of n rigid bars c_0 … c_{n−1} holds n + 1 points: the joints
q_0 (the root) … q_{n−1} and the effector e. Index 0 is the root, index n the
effector. This is the counterpart of the hierarchy of spheres ``root`` …
``effector`` of the Unity scene, and :meth:`Chain.rotate_around` is the
counterpart of Unity's ``Transform.RotateAround``: it turns a joint's children.
"""

from __future__ import annotations

import numpy as np

from .geometry import (
    DIMENSIONS,
    LARGEST,
    ZERO_LENGTH,
    GeometryError,
    as_angle,
    as_vector,
    real_array,
    rotation_matrix_2d,
    rotation_matrix_3d,
    short_repr,
    unit,
)
from .messages import say


class ChainError(GeometryError):
    """A chain used in a way it cannot be (a bad joint index, an axis in 2D …)."""

    code = "chain_misuse"


class JointIndexError(ChainError):
    """A joint index out of range, or not an integer."""

    code = "joint_index"


class PastRootError(JointIndexError):
    """A joint index below 0: the recursion went past the root q_0."""

    code = "past_root"


class Chain:
    """A kinematic chain of n bars, in 2D or 3D.

    Build one with :meth:`Chain.straight` or :meth:`Chain.from_points`.
    The bar lengths are fixed at construction and kept (to 1e-12) by every
    rotation.

    Examples
    --------
    >>> chain = Chain.straight([1.0, 1.0, 0.5])
    >>> chain.n_joints
    3
    >>> chain.effector
    array([2.5, 0. ])
    >>> chain.rotate_around(0, np.pi / 2)
    >>> np.round(chain.effector, 12)
    array([0. , 2.5])
    """

    def __init__(self, points) -> None:
        points = _as_points(points)
        bars = np.diff(points, axis=0)
        lengths = np.linalg.norm(bars, axis=1)
        short = np.flatnonzero(lengths < ZERO_LENGTH)
        if short.size:
            i = int(short[0])
            raise ValueError(say("model.chain.zero_bar", bar=i, next=i + 1,
                                 point=points[i].tolist()))
        self._root = points[0].copy()
        self._lengths = lengths
        self._directions = bars / lengths[:, None]
        self._points = points.copy()

    # ----------------------------------------------------------- constructors
    @classmethod
    def from_points(cls, points) -> Chain:
        """A chain through the given points q_0, …, q_{n−1}, e (shape ``(n + 1, d)``).

        Examples
        --------
        >>> Chain.from_points([[0, 0], [1, 0], [1, 1]]).lengths
        array([1., 1.])
        """
        return cls(points)

    @classmethod
    def straight(cls, lengths, dim: int = 2, root=None, direction=None) -> Chain:
        """A straight chain of bars of the given `lengths`, from `root` along `direction`.

        Parameters
        ----------
        lengths : sequence of float
            The n bar lengths, all positive.
        dim : int
            2 or 3.
        root : array_like, optional
            Position of q_0; the origin by default.
        direction : array_like, optional
            Direction of the chain; Ox by default.

        Examples
        --------
        >>> Chain.straight([2, 1], dim=3, direction=[0, 0, 1]).effector
        array([0., 0., 3.])
        """
        if dim not in DIMENSIONS:
            raise ValueError(say("model.chain.dim", dim=repr(dim)))
        lengths = _as_lengths(lengths)
        root = np.zeros(dim) if root is None else as_vector(root, dim, "root")
        ox = np.eye(dim)[0]
        direction = ox if direction is None else as_vector(direction, dim, "direction")
        if float(np.linalg.norm(direction)) < ZERO_LENGTH:
            raise ValueError(say("model.chain.zero_direction"))
        offsets = np.concatenate([[0.0], np.cumsum(lengths)])
        return cls(root + offsets[:, None] * unit(direction))

    @classmethod
    def from_angles(cls, lengths, thetas) -> Chain:
        """The 2D chain of bars `lengths` posed at the relative angles `thetas`.

        The pose of forward kinematics: θ_0 is measured from Ox, θ_i from the direction
        of bar c_{i−1} (see :attr:`thetas`, its inverse).

        Examples
        --------
        >>> np.round(Chain.from_angles([1.0, 1.0], [np.pi / 2, -np.pi / 2]).points, 12)
        array([[0., 0.],
               [0., 1.],
               [1., 1.]])
        """
        lengths = _as_lengths(lengths)
        thetas = _as_thetas(thetas, lengths.size)
        angles = np.cumsum(thetas)
        bars = lengths[:, None] * np.column_stack([np.cos(angles), np.sin(angles)])
        return cls(np.vstack([np.zeros((1, 2)), np.cumsum(bars, axis=0)]))

    def copy(self) -> Chain:
        """An independent copy of this chain (same class, same points)."""
        twin = object.__new__(type(self))
        twin.__dict__.update({k: np.copy(v) if isinstance(v, np.ndarray) else v
                              for k, v in self.__dict__.items()})
        return twin

    # ------------------------------------------------------------- reading
    @property
    def n_joints(self) -> int:
        """n, the number of joints q_0 … q_{n−1} (and of bars)."""
        return len(self._lengths)

    @property
    def dim(self) -> int:
        """2 or 3."""
        return self._root.shape[0]

    @property
    def points(self) -> np.ndarray:
        """The n + 1 points q_0, …, q_{n−1}, e as a read-only ``(n + 1, d)`` array (a copy:
        nothing written into it reaches the chain)."""
        points = self._points.copy()
        points.flags.writeable = False
        return points

    @property
    def lengths(self) -> np.ndarray:
        """The n bar lengths (fixed at construction)."""
        return self._lengths.copy()

    @property
    def reach(self) -> float:
        """The sum of the bar lengths: no point farther from the root can be reached."""
        return float(self._lengths.sum())

    @property
    def root(self) -> np.ndarray:
        """p_0, the position of the root q_0."""
        return self._root.copy()

    @property
    def effector(self) -> np.ndarray:
        """p_e, the position of the effector e."""
        return self._points[-1].copy()

    def joint(self, i: int) -> np.ndarray:
        """p_i, the position of the joint q_i (0 ≤ i ≤ n − 1).

        Examples
        --------
        >>> Chain.straight([1, 2]).joint(1)
        array([1., 0.])
        """
        return self._points[self._check_joint(i)].copy()

    def distance_to(self, target) -> float:
        """|p_e p_t|, the distance from the effector to `target`."""
        return float(np.linalg.norm(as_vector(target, self.dim, "target") - self._points[-1]))

    @property
    def thetas(self) -> np.ndarray:
        """The relative angles θ_0 … θ_{n−1} of a 2D chain, each in (−π, π].

        θ_0 is measured from Ox, θ_i from the direction of bar c_{i−1}.

        Examples
        --------
        >>> np.round(Chain.from_points([[0, 0], [0, 1], [-1, 1]]).thetas / np.pi, 12)
        array([0.5, 0.5])
        """
        if self.dim != 2:
            raise ChainError(say("model.chain.thetas_2d_only"))
        z = self._directions[:, 0] + 1j * self._directions[:, 1]
        previous = np.concatenate([[1.0 + 0j], z[:-1]])
        angles = np.angle(z / previous)
        return np.where(angles <= -np.pi, np.pi, angles)

    # ------------------------------------------------------------- moving
    def rotate_around(self, i: int, angle: float, axis=None) -> None:
        """Rotate q_{i+1}, …, e about the joint q_i by `angle` radians.

        In 2D the rotation is counter-clockwise about Oz and `axis` is not
        given; in 3D `axis` is required and the rotation follows the
        right-hand rule. q_0 … q_i do not move; every bar keeps its length.

        Raises
        ------
        ValueError
            For a joint index out of range, a non-finite angle, an axis given
            in 2D or missing in 3D, a zero or non-finite axis.
        """
        i = self._check_joint(i)
        angle = as_angle(angle)
        matrix = self._rotation(angle, axis)
        turned = self._directions[i:] @ matrix.T
        self._directions[i:] = turned / np.linalg.norm(turned, axis=1)[:, None]
        self._update_points(i)

    def _rotation(self, angle: float, axis) -> np.ndarray:
        if self.dim == 2:
            if axis is not None:
                raise ChainError(say("model.chain.axis_in_2d", axis=repr(axis)))
            return rotation_matrix_2d(angle)
        if axis is None:
            raise ChainError(say("model.chain.axis_needed"))
        return rotation_matrix_3d(axis, angle)

    def _update_points(self, start: int) -> None:
        bars = self._directions[start:] * self._lengths[start:, None]
        self._points[start + 1:] = self._points[start] + np.cumsum(bars, axis=0)

    def _check_joint(self, i) -> int:
        n = self.n_joints
        if isinstance(i, bool) or not isinstance(i, (int, np.integer)):
            raise JointIndexError(say("model.chain.joint_not_integer", last=n - 1,
                                      index=short_repr(i)))
        if not 0 <= i < n:
            kind = "joint_is_effector" if i == n else "joint_past_root" if i < 0 else \
                "joint_out_of_range"
            error = PastRootError if i < 0 else JointIndexError
            raise error(say(f"model.chain.{kind}", index=i, last=n - 1))
        return int(i)

    def __repr__(self) -> str:
        points = np.array2string(self._points, precision=3, separator=", ", suppress_small=True)
        return f"Chain({self.dim}D, n_joints={self.n_joints}, points={points})"


def _as_points(points) -> np.ndarray:
    array = real_array(points, lambda: say("model.chain.points_type", value=short_repr(points)))
    if array.ndim != 2 or array.shape[1] not in DIMENSIONS or array.shape[0] < 2:
        raise ValueError(say("model.chain.points_shape", shape=array.shape))
    if not np.all(np.isfinite(array)):
        raise ValueError(say("model.chain.points_finite"))
    if np.any(np.abs(array) > LARGEST):
        raise ValueError(say("model.chain.points_largest", largest=f"{LARGEST:g}"))
    return array


def _as_lengths(lengths) -> np.ndarray:
    array = real_array(lengths, lambda: say("model.chain.lengths_type", value=short_repr(lengths)))
    if array.ndim != 1 or array.size == 0:
        raise ValueError(say("model.chain.lengths_shape", shape=array.shape))
    if not np.all(np.isfinite(array)) or np.any(array <= 0) or np.any(array > LARGEST):
        raise ValueError(say("model.chain.lengths_positive", lengths=array.tolist()))
    return array


def _as_thetas(thetas, n: int) -> np.ndarray:
    array = real_array(thetas, lambda: say("model.chain.thetas_type", n=n,
                                           value=short_repr(thetas)))
    if array.shape != (n,):
        raise ValueError(say("model.chain.thetas_shape", n=n, shape=array.shape))
    if not np.all(np.isfinite(array)):
        raise ValueError(say("model.chain.thetas_finite", thetas=array.tolist()))
    return array
