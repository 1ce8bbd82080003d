// The thesis' own numbers of chapter 7 (A. Stumpf 2010, measured on the DD2010 robot with a
// 1.6 GHz Atom in the Darmstadt Dribblers' lab), the reference our report sets its figures
// beside. Constants only; every figure of ours is computed.
#pragma once

namespace eval::thesis {

// Table 7.1: relative CPU payload (% of the whole robot application, Valgrind).
inline constexpr double kTable71OccupancyWithoutLut = 11.5;
inline constexpr double kTable71OccupancyWithLut = 14.22;
inline constexpr double kTable71EntropyWithoutLut = 32.95;
inline constexpr double kTable71EntropyWithLut = 25.12;
inline constexpr double kTable71TotalWithoutLut = 47.52;
inline constexpr double kTable71TotalWithLut = 42.3;

// Table 7.3: execution times (ms) and approximate CPU usage (%) per component.
inline constexpr double kTable73OccupancyMin = 2.95;
inline constexpr double kTable73OccupancyMax = 6.7;
inline constexpr double kTable73OccupancyMean = 3.8;
inline constexpr double kTable73OccupancyCpu = 10.35;
inline constexpr double kTable73EntropyMin = 5.4;
inline constexpr double kTable73EntropyMax = 15.6;
inline constexpr double kTable73EntropyMean = 9.9;
inline constexpr double kTable73EntropyCpu = 26.92;
inline constexpr double kTable73TotalMin = 8.9;
inline constexpr double kTable73TotalMax = 19.68;
inline constexpr double kTable73TotalMean = 13.7;
inline constexpr double kTable73TotalCpu = 37.3;

// Table 7.4: pole positions relative to the robot (mm).
inline constexpr double kTable74Dx[3] = {1500.0, 2500.0, 1500.0};
inline constexpr double kTable74Dy[3] = {0.0, 0.0, 1000.0};

// Table 7.5: σ of the errors (mm).
inline constexpr double kTable75Sector[3] = {227.92, 227.2, 383.0};
inline constexpr double kTable75Occupied[3] = {33.0, 50.69, 192.55};
inline constexpr double kTable75Free[3] = {40.22, 44.69, 43.9};

// Table 7.6 (experiment 1, robot on the centre circle), %: ball validity, field, front.
inline constexpr double kTable76Active[3] = {79.99, 75.02, 99.64};
inline constexpr double kTable76Localization[3] = {71.98, 87.69, 92.33};
inline constexpr double kTable76BallTracking[3] = {99.26, 41.45, 75.38};

// Table 7.7 (experiment 2, robot walking around the ball), %.
inline constexpr double kTable77Active[3] = {79.96, 75.31, 100.0};
inline constexpr double kTable77LookAtBall[3] = {97.01, 53.33, 45.02};

// 7.2: "at least two sectors are defined as occupied, although there is no obstacle".
inline constexpr double kSectorPhantomsFigure72 = 2.0;
inline constexpr double kGridPhantomsFigure72 = 0.0;

// 7.1: the cognition layer runs at 30 Hz.
inline constexpr double kFrameRate = 30.0;

}  // namespace eval::thesis
