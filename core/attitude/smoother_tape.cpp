#include "attitude/smoother_tape.hpp"

#include <stdexcept>

#include "math/rotation.hpp"

namespace divenav {

template <int R>
void SmootherTape::record(std::uint32_t row, UpdateKind kind, const Eigen::Vector3d& h_parameters,
                          const Eigen::Matrix<double, R, 1>& innovation,
                          const Eigen::Matrix<double, 6, R>& gain,
                          const Eigen::Matrix<double, R, R>& s) {
  if (!rows_.empty() && rows_.back().row == row && rows_.back().count >= 3) {
    throw std::logic_error("smoother tape: more than three updates in one row");
  }
  if (rows_.empty() || rows_.back().row != row) {
    rows_.push_back({row, static_cast<std::uint32_t>(data_.size()), 0});
  }
  ++rows_.back().count;
  data_.push_back(static_cast<float>(kind));
  for (int i = 0; i < R; ++i) data_.push_back(static_cast<float>(innovation(i)));
  if (kind != UpdateKind::zero_rate) {
    for (int i = 0; i < 3; ++i) data_.push_back(static_cast<float>(h_parameters(i)));
  }
  for (int c = 0; c < R; ++c) {
    for (int r = 0; r < 6; ++r) data_.push_back(static_cast<float>(gain(r, c)));
  }
  for (int c = 0; c < R; ++c) {
    for (int r = 0; r < R; ++r) data_.push_back(static_cast<float>(s(r, c)));
  }
}

template void SmootherTape::record<1>(std::uint32_t, UpdateKind, const Eigen::Vector3d&,
                                      const Eigen::Matrix<double, 1, 1>&,
                                      const Eigen::Matrix<double, 6, 1>&,
                                      const Eigen::Matrix<double, 1, 1>&);
template void SmootherTape::record<3>(std::uint32_t, UpdateKind, const Eigen::Vector3d&,
                                      const Eigen::Matrix<double, 3, 1>&,
                                      const Eigen::Matrix<double, 6, 3>&,
                                      const Eigen::Matrix<double, 3, 3>&);

void SmootherTape::anchor(std::uint32_t row, const Matrix6d& covariance_after,
                          const Eigen::Vector3d& bias_after) {
  anchors_.push_back({row, PackedCovariance::pack(covariance_after), bias_after});
}

Eigen::Matrix<double, 3, 6> SmootherTape::jacobian(UpdateKind kind,
                                                   const Eigen::Vector3d& parameters) {
  Eigen::Matrix<double, 3, 6> h = Eigen::Matrix<double, 3, 6>::Zero();
  switch (kind) {
    case UpdateKind::gravity:
      h.leftCols<3>() = skew(parameters);
      break;
    case UpdateKind::heading:
      h.block<1, 3>(0, 0) = parameters.transpose();
      break;
    case UpdateKind::zero_rate:
      h.rightCols<3>().setIdentity();
      break;
  }
  return h;
}

void SmootherTape::updates_at(std::uint32_t row, RowUpdates& out) const {
  out.count = 0;
  while (row_cursor_ > 0 && rows_[row_cursor_ - 1].row > row) --row_cursor_;
  if (row_cursor_ == 0 || rows_[row_cursor_ - 1].row != row) return;
  const RowSpan& span = rows_[row_cursor_ - 1];
  std::size_t at = span.offset;
  for (std::uint32_t n = 0; n < span.count && out.count < static_cast<int>(out.updates.size());
       ++n) {
    RecordedUpdate& update = out.updates[static_cast<std::size_t>(out.count++)];
    update.kind = static_cast<UpdateKind>(static_cast<int>(data_[at++]));
    update.dimension = update.kind == UpdateKind::heading ? 1 : 3;
    const int r = update.dimension;
    update.innovation.setZero();
    for (int i = 0; i < r; ++i) update.innovation(i) = data_[at++];
    Eigen::Vector3d parameters = Eigen::Vector3d::Zero();
    if (update.kind != UpdateKind::zero_rate) {
      for (int i = 0; i < 3; ++i) parameters(i) = data_[at++];
    }
    update.h = jacobian(update.kind, parameters);
    update.gain.setZero();
    update.s.setZero();
    for (int c = 0; c < r; ++c) {
      for (int i = 0; i < 6; ++i) update.gain(i, c) = data_[at++];
    }
    for (int c = 0; c < r; ++c) {
      for (int i = 0; i < r; ++i) update.s(i, c) = data_[at++];
    }
  }
}

bool SmootherTape::anchored_at(std::uint32_t row, Matrix6d& covariance,
                               Eigen::Vector3d& bias) const {
  while (anchor_cursor_ > 0 && anchors_[anchor_cursor_ - 1].row > row) --anchor_cursor_;
  if (anchor_cursor_ == 0 || anchors_[anchor_cursor_ - 1].row != row) return false;
  covariance = anchors_[anchor_cursor_ - 1].covariance.unpack();
  bias = anchors_[anchor_cursor_ - 1].bias;
  return true;
}

void SmootherTape::rewind_to_end() const {
  row_cursor_ = rows_.size();
  anchor_cursor_ = anchors_.size();
}

std::size_t SmootherTape::bytes() const {
  return data_.size() * sizeof(float) + rows_.size() * sizeof(RowSpan) +
         anchors_.size() * sizeof(Anchor);
}

}  // namespace divenav
