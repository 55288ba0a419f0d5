#include "tauguard/hal/fri/rejection.hpp"

namespace tauguard::fri {

const char* rejection_name(Rejection r) {
  switch (r) {
    case Rejection::kNone: return "accepted";
    case Rejection::kTruncated: return "truncated";
    case Rejection::kOversized: return "oversized";
    case Rejection::kWrongDatagramId: return "wrong_datagram_id";
    case Rejection::kWrongPacketSize: return "wrong_packet_size";
    case Rejection::kNonFinite: return "non_finite";
    case Rejection::kBadState: return "bad_state";
    case Rejection::kBadQuality: return "bad_quality";
    case Rejection::kBadControlMode: return "bad_control_mode";
    case Rejection::kBadSampleTime: return "bad_sample_time";
    case Rejection::kJointPositionOutOfRange: return "joint_position_out_of_range";
    case Rejection::kCommandedPositionOutOfRange: return "commanded_position_out_of_range";
    case Rejection::kJointTorqueOutOfRange: return "joint_torque_out_of_range";
    case Rejection::kExternalTorqueOutOfRange: return "external_torque_out_of_range";
    case Rejection::kGravityOutOfRange: return "gravity_out_of_range";
    case Rejection::kMassMatrixImplausible: return "mass_matrix_implausible";
    case Rejection::kCartesianOutOfRange: return "cartesian_out_of_range";
    case Rejection::kSequenceRepeat: return "sequence_repeat";
    case Rejection::kSequenceBackward: return "sequence_backward";
    case Rejection::kSequenceJump: return "sequence_jump";
    case Rejection::kCount: break;
  }
  return "unknown";
}

}  // namespace tauguard::fri
