// GridMapDrawingGaussian (thesis 6.1.4, 6.19-6.25): a 2-D Gaussian drawn over the ellipse its
// covariance and a χ²₂ quantile define, each cell weighted by its Mahalanobis distance (2.25).
#pragma once

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "grid/drawing_ellipse.hpp"

namespace grid {

// χ²₂ quantile in closed form (errata 6.21): P(Δ² ≤ q) = 1 − exp(−q/2) ⇒ q = −2 ln(1 − p).
inline double chiSquare2Quantile(double probability) {
  return -2.0 * std::log1p(-std::clamp(probability, 0.0, 1.0 - 1e-12));
}

// 6.22-6.24 (6.24 as corrected, Σ = T_α Σ₀ T_αᵀ): the covariance of an object whose position is
// known to lie in an ellipse of diameter d stretched by (a, b) and rotated by α.
inline Eigen::Matrix2d covarianceFromShape(double diameter, double a, double b, double angle) {
  const double sigma1 = diameter * a;  // 6.22
  const double sigma2 = diameter * b;
  const Eigen::Matrix2d sigma0 =
      Eigen::Vector2d(sigma1 * sigma1, sigma2 * sigma2).asDiagonal();  // 6.23
  const Eigen::Matrix2d rotation = Eigen::Rotation2Dd(angle).toRotationMatrix();
  return rotation * sigma0 * rotation.transpose();
}

// 6.25: the diameter that covers probability p.
inline double diameterForQuantile(double diameter, double probability) {
  return diameter * std::sqrt(chiSquare2Quantile(probability));
}

// The ellipse of 6.19-6.21 for a covariance: eigenvectors give α (6.20), the semi-axes are
// sqrt(λᵢ)·sqrt(χ²₂(p)) (errata 6.21).
inline Ellipse gaussianEllipse(const Eigen::Vector2d& mean, const Eigen::Matrix2d& covariance,
                               double probability) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(covariance);
  const Eigen::Vector2d lambda = solver.eigenvalues().cwiseMax(0.0);
  const Eigen::Vector2d first = solver.eigenvectors().col(1);  // largest eigenvalue
  const double bound = std::sqrt(chiSquare2Quantile(probability));
  return {mean, Eigen::Vector2d(std::sqrt(lambda(1)) * bound, std::sqrt(lambda(0)) * bound),
          std::atan2(first.y(), first.x())};
}

struct GaussianParameters {
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Identity();
  // Probability mass the drawn ellipse covers (the χ²₂ bound of 6.21).
  double quantile = 0.95;
};

// Draws the Gaussian: a cell at Mahalanobis distance Δ from the mean gets
// scale(value, ValueScaling·exp(−Δ²/2)). The thesis says the Mahalanobis distance "is used as
// updating value"; the value has to fall from the centre outwards, and the Gaussian profile of
// Δ is the reading DESIGN.md agrees on: 1 at the mean, 0.61 at Δ = 1, 0.14 at Δ = 2.
// Σ⁻¹ is computed once per drawing (6.1.4). A singular or non-finite Σ draws nothing.
template <GridCell Cell, class Merge>
requires MergeFunction<Merge, Cell>
int drawGaussian(GridMap<Cell>& map, const GaussianParameters& gaussian, float value,
                 const Merge& merge, const DrawOptions& options = {}) {
  const Eigen::Matrix2d& sigma = gaussian.covariance;
  const double determinant = sigma.determinant();
  if (!sigma.allFinite() || !gaussian.mean.allFinite() || !(determinant > 1e-18)) {
    return 0;
  }
  const Eigen::Matrix2d inverse = sigma.inverse();
  const double bound = chiSquare2Quantile(gaussian.quantile);
  const Ellipse ellipse = gaussianEllipse(gaussian.mean, sigma, gaussian.quantile);
  const MergeOptions mergeOptions = options.mergeOptions();
  int merged = 0;
  forEachDrawableCell(map, gaussian.mean, ellipseHalfExtents(ellipse), options,
                      [&](Cell& cell, const Eigen::Vector2d& offset) {
                        const double mahalanobis2 = offset.dot(inverse * offset);  // Δ² of 2.25
                        if (mahalanobis2 > bound) {
                          return;
                        }
                        const float weight = options.valueScaling *
                                             static_cast<float>(std::exp(-0.5 * mahalanobis2));
                        merged += mergeCell(cell, merge.scale(value, weight), merge, mergeOptions);
                      });
  return merged;
}

}  // namespace grid
