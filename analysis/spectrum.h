#pragma once
// Amplitude spectrum of a uniformly sampled signal, to check that the pad traces oscillate at
// the drive frequency.  A direct discrete Fourier transform: the traces are a few thousand
// samples, so O(N²) costs milliseconds and needs no FFT library or power-of-two length.

#include <vector>

namespace beltsim::analysis {

struct Spectrum
{
  std::vector<double> frequency; // k / (N dt), k = 0 .. N/2 [Hz]
  std::vector<double> amplitude; // |X_k| · 2/N (amplitude of a sine at that frequency)
};

// Spectrum of the signal with its mean removed.
Spectrum amplitude_spectrum(const std::vector<double>& value, double dt);

// Frequency of the largest amplitude above zero [Hz]; 0 for fewer than four samples.
double dominant_frequency(const std::vector<double>& value, double dt);

} // namespace beltsim::analysis
