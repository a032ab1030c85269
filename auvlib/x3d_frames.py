"""Frames and rotations between our north-east-down frame and X3D's y-up frame.

Ours is north-east-down: x forward/north, y starboard/east, z down (right-handed). X3D is
right-handed with y up. The map is the proper rotation :data:`NED_TO_X3D`::

    X3D (X, Y, Z) = (x, -z, y)

so X3D's X points north, its Y up (a depth z sits at Y = -z) and its Z east. Orientations map
by conjugation, R_x3d = M R M^T with R = :func:`auvlib.kinematics.J1` (phi, theta, psi) and M =
:data:`NED_TO_X3D`; for the 3-DOF model (phi = theta = 0) that is a rotation by -psi about
X3D's +Y. The X3D scene is the true geometry: seen from above (the "top" viewpoint, north up),
east is to the right. The book's 2-D plots draw x right and y up, which is that map mirrored.
"""

from __future__ import annotations

import math

import numpy as np

__all__ = [
    "NED_TO_X3D",
    "axis_angle_to_matrix",
    "look_at_orientation",
    "matrix_to_axis_angle",
    "matrix_to_quaternion",
    "ned_rotation_to_x3d",
    "ned_to_x3d",
    "x3d_to_ned",
]

#: The proper rotation from our NED frame (x north, y east, z down) to X3D's y-up frame:
#: X3D (X, Y, Z) = (x, -z, y). det = +1.
NED_TO_X3D = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]])


def ned_to_x3d(points) -> np.ndarray:
    """Map points (..., 3) from our NED frame to X3D's y-up frame: (x, y, z) -> (x, -z, y).

    Parameters
    ----------
    points : array_like
        (..., 3) positions (x north, y east, z down) [m].
    """
    p = np.asarray(points, dtype=float)
    if p.shape[-1] != 3:
        raise ValueError(f"points must have a last axis of length 3, got shape {p.shape}")
    return p @ NED_TO_X3D.T


def x3d_to_ned(points) -> np.ndarray:
    """Inverse of :func:`ned_to_x3d`: (X, Y, Z) -> (X, Z, -Y).

    Parameters
    ----------
    points : array_like
        (..., 3) positions in X3D's frame (Y up) [m].
    """
    p = np.asarray(points, dtype=float)
    if p.shape[-1] != 3:
        raise ValueError(f"points must have a last axis of length 3, got shape {p.shape}")
    return p @ NED_TO_X3D


def matrix_to_quaternion(R) -> np.ndarray:
    """Unit quaternion (w, x, y, z), w >= 0, of a rotation matrix (Shepperd's method).

    Parameters
    ----------
    R : array_like
        A 3x3 rotation matrix (orthogonal to 1e-9).
    """
    R = np.asarray(R, dtype=float)
    if R.shape != (3, 3) or not np.allclose(R @ R.T, np.eye(3), atol=1e-9):
        raise ValueError("R must be a 3x3 rotation matrix")
    tr = np.trace(R)
    i = int(np.argmax([tr, R[0, 0], R[1, 1], R[2, 2]]))
    if i == 0:
        s = 2.0 * math.sqrt(1.0 + tr)
        q = [0.25 * s, (R[2, 1] - R[1, 2]) / s, (R[0, 2] - R[2, 0]) / s, (R[1, 0] - R[0, 1]) / s]
    elif i == 1:
        s = 2.0 * math.sqrt(1.0 + R[0, 0] - R[1, 1] - R[2, 2])
        q = [(R[2, 1] - R[1, 2]) / s, 0.25 * s, (R[0, 1] + R[1, 0]) / s, (R[0, 2] + R[2, 0]) / s]
    elif i == 2:
        s = 2.0 * math.sqrt(1.0 + R[1, 1] - R[0, 0] - R[2, 2])
        q = [(R[0, 2] - R[2, 0]) / s, (R[0, 1] + R[1, 0]) / s, 0.25 * s, (R[1, 2] + R[2, 1]) / s]
    else:
        s = 2.0 * math.sqrt(1.0 + R[2, 2] - R[0, 0] - R[1, 1])
        q = [(R[1, 0] - R[0, 1]) / s, (R[0, 2] + R[2, 0]) / s, (R[1, 2] + R[2, 1]) / s, 0.25 * s]
    q = np.array(q)
    q /= np.linalg.norm(q)
    return -q if q[0] < 0 else q


def matrix_to_axis_angle(R) -> np.ndarray:
    """X3D SFRotation (ax, ay, az, angle) of a rotation matrix; unit axis, angle in [0, pi] [rad].

    The identity gives (0, 1, 0, 0).

    Parameters
    ----------
    R : array_like
        A 3x3 rotation matrix, already in X3D's frame (see :func:`ned_rotation_to_x3d`).
    """
    w, *v = matrix_to_quaternion(R)
    v = np.array(v)
    s = np.linalg.norm(v)
    if s < 1e-12:
        return np.array([0.0, 1.0, 0.0, 0.0])
    return np.array([*(v / s), 2.0 * math.atan2(s, w)])


def axis_angle_to_matrix(rotation) -> np.ndarray:
    """Rotation matrix of an X3D SFRotation (Rodrigues' formula).

    Parameters
    ----------
    rotation : array_like
        Four finite numbers (ax, ay, az, angle): a non-zero axis (normalised here) and the
        angle about it [rad].
    """
    r = np.asarray(rotation, dtype=float)
    if r.shape != (4,) or not np.all(np.isfinite(r)):
        raise ValueError(f"rotation must be 4 finite numbers (axis, angle), got {rotation!r}")
    n = np.linalg.norm(r[:3])
    if n == 0:
        raise ValueError("rotation axis must be non-zero")
    k = r[:3] / n
    K = np.array([[0.0, -k[2], k[1]], [k[2], 0.0, -k[0]], [-k[1], k[0], 0.0]])
    a = r[3]
    return np.eye(3) + math.sin(a) * K + (1.0 - math.cos(a)) * K @ K


def ned_rotation_to_x3d(R) -> np.ndarray:
    """The X3D SFRotation of a body-to-NED rotation R: axis-angle of M R M^T.

    Parameters
    ----------
    R : array_like
        3x3 body-to-NED rotation, e.g. J1(phi, theta, psi) of (A.1); M is :data:`NED_TO_X3D`.
    """
    return matrix_to_axis_angle(NED_TO_X3D @ np.asarray(R, dtype=float) @ NED_TO_X3D.T)


def look_at_orientation(direction, up=(0.0, 1.0, 0.0)) -> np.ndarray:
    """Viewpoint orientation (SFRotation) looking along ``direction`` with ``up`` roughly up.

    Both vectors are in X3D coordinates. An X3D camera looks along its local -Z with +Y up, so
    the rotation maps -Z to ``direction`` and +Y to the part of ``up`` orthogonal to it.

    Parameters
    ----------
    direction : array_like
        Viewing direction (3,), non-zero (any length).
    up : array_like
        Approximate up vector (3,), not parallel to ``direction`` (default X3D's +Y).
    """
    d = np.asarray(direction, dtype=float)
    u = np.asarray(up, dtype=float)
    if np.linalg.norm(d) == 0:
        raise ValueError("direction must be non-zero")
    d = d / np.linalg.norm(d)
    u = u - np.dot(u, d) * d
    if np.linalg.norm(u) < 1e-9:
        raise ValueError("up must not be parallel to direction")
    u = u / np.linalg.norm(u)
    right = np.cross(d, u)
    return matrix_to_axis_angle(np.column_stack([right, u, -d]))
