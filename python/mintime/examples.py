"""Problems written in Python with mintime.Problem, to read and to copy: each the Python twin of a
problem mintime builds in C++, with the same operations in the same order, so that both solve to
the same iterates (tests/python/test_problem.py checks it; docs/benchmarks.md times them).

    import mintime.examples
    p = mintime.examples.torque_arm()
    mintime.solve(p, method="hermite-simpson", intervals=100, tf_guess=[1.0])
"""

import math

import numpy as np

from . import cos, sin
from .problem import Problem

__all__ = ["oscillator", "torque_arm", "arm_acceleration", "coriolis_and_gravity"]


def oscillator(start=(1.0, 0.0), bound=1.0):
    """ẍ = −x + u, |u| ≤ bound, from `start` to rest at the origin in minimum time (Pontryagin et al.
    1962, §I.6): the C++ harmonic_oscillator_problem."""
    def dynamics(x, u):
        return [x[1], -x[0] + u[0]]
    return Problem(dynamics, initial_state=list(start), final_state=[0.0, 0.0], control_lower=[-bound],
                   control_upper=[bound], final_time_guess=4.0, name="oscillator")


# The paper's arm (point masses m1 = m2 = 1 kg, links l1 = l2 = 1 m, g = 9.81 m/s²).
M1 = M2 = L1 = L2 = 1.0
G = 9.81
START = (-math.pi / 3.0, math.pi / 2.0)
TARGET = (math.pi / 2.0, -math.pi / 2.0)


def coriolis_and_gravity(theta, theta_dot, sin=sin):
    """C(θ, θ̇) (Euler–Lagrange, h = m2 l1 l2 sin θ2) and G(θ), as lib/include/mintime/arm_dynamics.hpp."""
    h = M2 * L1 * L2 * sin(theta[1])
    w1, w2 = theta_dot[0], theta_dot[1]
    c = [-h * (2.0 * w1 * w2 + w2 * w2), h * w1 * w1]
    outer = M2 * G * L2 * sin(theta[0] + theta[1])
    return c, [-(M1 + M2) * G * L1 * sin(theta[0]) - outer, -outer]


def arm_acceleration(theta, theta_dot, tau):
    """θ̈ = M(θ)⁻¹(τ − C − G) by Cramer's rule (M is positive definite)."""
    coupling = M2 * L1 * L2 * cos(theta[1])
    d4 = M2 * L2 * L2
    d1, d2 = (M1 + M2) * L1 * L1 + d4 + 2.0 * coupling, d4 + coupling
    c, g = coriolis_and_gravity(theta, theta_dot)
    b = [tau[0] - c[0] - g[0], tau[1] - c[1] - g[1]]
    det = d1 * d4 - d2 * d2
    return [(d4 * b[0] - d2 * b[1]) / det, (d1 * b[1] - d2 * b[0]) / det]


def torque_arm(start=START, target=TARGET, torque_limit=(30.0, 30.0)):
    """The two-link arm from rest at `start` to rest at `target` in minimum time with
    |τᵢ| ≤ torque_limit[i]: the C++ arm_torque_problem, its start the straight line at constant
    rate with the torques of inverse dynamics (θ̈ = 0) along it."""
    start, target = np.asarray(start, dtype=float), np.asarray(target, dtype=float)

    def dynamics(x, u):
        a = arm_acceleration(x[:2], x[2:], u)
        return [x[2], x[3], a[0], a[1]]

    def straight_line(tf):
        t = np.linspace(0.0, tf, 33)
        theta = start + np.outer(t / tf, target - start)
        theta_dot = np.tile((target - start) / tf, (33, 1))
        theta_dot[0] = theta_dot[-1] = 0.0
        tau = []
        for th, w in zip(theta, theta_dot):
            c, g = coriolis_and_gravity(th, w, math.sin)
            tau.append([(0.0 + c[0]) + g[0], (0.0 + c[1]) + g[1]])  # M·0 + C + G
        return t, np.hstack([theta, theta_dot]), np.array(tau)

    limit = [float(v) for v in torque_limit]
    return Problem(dynamics, initial_state=[*start, 0.0, 0.0], final_state=[*target, 0.0, 0.0],
                   control_lower=[-v for v in limit], control_upper=limit, guess=straight_line, name="torque-arm",
                   state_names=["theta1", "theta2", "theta1_dot", "theta2_dot"], control_names=["tau1", "tau2"])
