# %% [markdown]
# # Your own problem, written in Python: solve, refine, verify a law, plot
#
# The harmonic oscillator ẍ = −x + u, |u| ≤ 1, from (2.5, 1) to rest in minimum time
# (Pontryagin et al. 1962, §I.6): its optimal arcs are circles about (±1, 0), its optimal feedback
# switches on a curve of unit semicircles. The dynamics are an ordinary Python function, recorded
# once into an expression graph that mintime's C++ core differentiates exactly; no compiler runs.
# A notebook in script form (cells marked `# %%`); CTest runs it without a display and checks what
# it prints. Run it yourself with
# `PYTHONPATH=build/python python3 docs/examples/10_python_problem.py [OUTPUT_DIR]`.

# %%
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")  # no display needed; the figure goes to a file
import matplotlib.pyplot as plt

import mintime

output = sys.argv[1] if len(sys.argv) > 1 else "."
os.makedirs(output, exist_ok=True)

# %% [markdown]
# ## 1. The problem: dynamics, bounds, where it starts and ends

# %%
def dynamics(x, u):
    return [x[1], -x[0] + u[0]]


problem = mintime.Problem(dynamics, initial_state=[2.5, 1.0], final_state=[0.0, 0.0], control_lower=[-1.0],
                          control_upper=[1.0], final_time_guess=5.0, state_names=["position", "velocity"],
                          control_names=["force"], name="oscillator")
print(problem)

# %% [markdown]
# ## 2. Solve by collocation, refine the switches, certify with Pontryagin's conditions

# %%
result = mintime.solve(problem, method="hermite-simpson", intervals=100, refine=True)
refined = result.refinement
switches = ", ".join(f"{t:.9f}" for t in refined.switch_times["force"])
print(f"collocation tf = {result.final_time:.6f} s, refined tf = {refined.final_time:.12f} s")
print(f"switches at {switches} s; certificate: {'passed' if refined.certificate.passed else 'failed'}")

# %% [markdown]
# ## 3. Verify a law: the semicircle switching curve passes, a damping law fails
# The law is any callable u = law(t, x). Velocity feedback −sgn(ẋ) also brings the oscillator to
# rest, but not in minimum time: the verifier says which condition it fails.

# %%
def semicircle_law(t, x):
    """−1 above the curve of unit semicircles about (±1, 0), (±3, 0), …, +1 below it."""
    a = abs(x[0])
    centre = 2.0 * math.floor(a / 2.0) + 1.0
    height = math.sqrt(max(0.0, 1.0 - (a - centre) ** 2))
    above = x[1] - (-height if x[0] > 0 else height)
    return -1.0 if above > 0 else 1.0 if above < 0 else (1.0 if x[0] > 0 else -1.0)


def damping_law(t, x):
    return -1.0 if x[1] > 0 else 1.0


report = mintime.verify(semicircle_law, problem=problem)
print(f"semicircle law: verdict: {report.verdict} ({len(report.checks)} checks, arrives at "
      f"{report.law_arrival:.3f} s)")
wrong = mintime.verify(damping_law, problem=problem, coverage_samples=8)
print(f"damping law: verdict: {wrong.verdict}, failed: {', '.join(wrong.failed)}")

# %% [markdown]
# ## 4. Plot: the optimum and both laws' closed loops in the phase plane

# %%
fig, ax = plt.subplots(figsize=(5, 5))
ax.plot(result.states[:, 0], result.states[:, 1], lw=3, alpha=0.4, label="optimum (collocation)")
ax.plot(report.closed_loop.states[:, 0], report.closed_loop.states[:, 1], label="semicircle law")
ax.plot(wrong.closed_loop.states[:, 0], wrong.closed_loop.states[:, 1], "--", label="damping law")
ax.set_xlabel("position")
ax.set_ylabel("velocity")
ax.set_aspect("equal")
ax.legend()
fig.tight_layout()
fig.savefig(os.path.join(output, "oscillator.png"), dpi=100)
print("figures written:", ", ".join(sorted(f for f in os.listdir(output) if f.endswith(".png"))))
