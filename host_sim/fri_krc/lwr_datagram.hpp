// The measurement datagram a KRC would send for the simulated LWR's state: what FRI carries
// is filled from the plant's sensors and from the KRC's own (nominal) model.
#pragma once

#include <cstdint>

#include "tauguard/formats/common/vectors.hpp"
#include "tauguard/hal/fri/datagrams.hpp"
#include "tauguard/host_sim/plant/rigid_body.hpp"

namespace tauguard::sim {

struct LwrState {
  Vec q_measured;    // encoder, rad
  Vec tau_sensor;    // joint torque sensors, N m
  Vec q_commanded;   // the KRC's joint command (the trajectory's reference), rad
};

// msrJntPos, msrJntTrq, cmdJntPos (offset 0) from `state`; gravity, massMatrix, the flange
// frame msrCartPos, and the flange's translational Jacobian rows from `nominal` at the
// measured q (the rotational rows are left zero: no consumer here reads them); estExtJntTrq
// as msrJntTrq - gravity (KUKA's estimate also subtracts the dynamic terms; at the slow
// speeds of the fake KRC's motions this is its main part). Monitor mode, position control,
// all drives on, sample times `period_s`.
fri::Measurement lwr_measurement(const RigidBody& nominal, const LwrState& state, std::uint16_t seq, double t,
                                 double period_s);

}  // namespace tauguard::sim
