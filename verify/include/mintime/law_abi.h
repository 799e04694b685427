/* The C ABI through which `mintime verify --law-library FILE.so` loads a feedback law compiled
 * elsewhere (docs/verification.md, "A law of your own"). Only mintime_law is required.
 *
 * mintime calls mintime_law_create once before every closed-loop run (and once per joint of the
 * arm), and mintime_law_destroy on what it returned when the run is over; a stateless law
 * defines neither and is passed a null state. The library is loaded and called only in a host
 * process of its own (unless `--law-in-process`): a crash, an exit, a hang or a call past its
 * time (`--law-timeout`) ends that process and fails the verification by a named check; u and
 * x are buffers of exactly m and n values, a write past either fails the run. */
#ifndef MINTIME_LAW_ABI_H
#define MINTIME_LAW_ABI_H

#ifdef __cplusplus
extern "C" {
#endif

/* Optional, with mintime_law_destroy: a fresh state for one run of a law with n states and m
 * controls; NULL refuses the sizes. */
void* mintime_law_create(int n, int m);

/* Required: writes u[0 .. m-1] for the state x[0 .. n-1] at time t (s since the run's start);
 * returns 0, or any other value for an error, which fails the run. */
int mintime_law(void* state, double t, const double* x, int n, double* u, int m);

/* Optional, with mintime_law_create: releases a state. */
void mintime_law_destroy(void* state);

/* Optional: the time-to-go V(x) the law claims, and its gradient (n values); returns 0 where it
 * is defined. */
int mintime_time_to_go(const double* x, int n, double* value, double* gradient);

#ifdef __cplusplus
}
#endif

#endif /* MINTIME_LAW_ABI_H */
