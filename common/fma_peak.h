// The core's float32 multiply-add peak: independent chains of the widest vector FMAs the build
// targets, on registers only. The yardstick for the network updates' measured multiply-add
// rate (bench BM_FmaPeakFloat32, and the arithmetic floor printed by `bench physics-limit`).
#pragma once

namespace codelevel {

// Vector lanes (floats per FMA) of the build's widest FMA.
int fma_peak_lanes();

// Scalar multiply-adds per call of fma_peak_rounds(1): chains x vector lanes.
int fma_peak_multiply_adds_per_round();

// Runs `rounds` rounds of independent vector FMAs; returns a checksum (keep it alive).
float fma_peak_rounds(int rounds);

// Measured peak in multiply-adds per second of thread CPU time: the best of `trials` runs of
// about 20 ms each (the best, because a peak is what the core can do, not what it did on average).
double measure_fma_peak(int trials = 5);

}  // namespace codelevel
