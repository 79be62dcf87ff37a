// Reads a fixed-size vector key (one value per axis; a scalar is broadcast to every axis) with its
// unit and range, for the parameter loaders of the Citation controllers.
#pragma once

#include <Eigen/Core>
#include <string_view>

#include "common/config.hpp"

namespace indisim::controller::citation {

template <int Size>
Eigen::Matrix<double, Size, 1> read_fixed_vector(const config::ParamReader& block,
                                                 std::string_view key, std::string_view description,
                                                 const Eigen::Matrix<double, Size, 1>& fallback,
                                                 config::Spec spec = {}) {
  const Eigen::VectorXd value =
      block.vector(key, description, Eigen::VectorXd(fallback), Size, spec);
  return value;
}

}  // namespace indisim::controller::citation
