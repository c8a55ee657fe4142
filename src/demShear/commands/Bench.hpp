// demShear bench: particle-steps per second of the lubricated (implicit and
// explicit) and dry cases, and what the host gives two threads: two 1-thread
// runs side by side, arithmetic alone with a step's synchronisations, and a
// cache line's round trip between the two CPUs (bench/README.md).
#pragma once

namespace demShear {

/// Run the benchmark and print its table; returns the exit status
int benchCommand(long steps, long long particles, int repeats);

}  // namespace demShear
