#pragma once

namespace povbench {

// The calling thread's CPU time, in ms, of one fixed workload (a blur and a
// reduction over a 640 x 480 float image, the kind of work a planner does
// per frame), the least of `runs` runs. Timings from two machines, or from
// one machine under two loads, are comparable after dividing by it: the
// runner times it before every episode, in the episode's thread, and
// reports the median, so it sees the load the planner calls saw; the gate
// scales its compute limits by the ratio of two reports' values. The
// workload uses no povbench code, so a change to the planners never moves
// it.
double TimeFixedWorkloadMs(int runs);

}  // namespace povbench
