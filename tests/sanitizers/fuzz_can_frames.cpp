// libFuzzer target: arbitrary bytes as a sequence of struct can_frame records (as they arrive
// on the SOCK_SEQPACKET link) into the hand's status assembler and command decoder.
#include <cstdlib>
#include <cstring>

#include "wire/can_protocol.hpp"

using namespace graspd::wire;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  can::CanIdMap map;
  map.fingers = 1 + (size > 0 ? data[0] % can::kMaxFingers : 4);
  map.joint_position_base = 0x200;
  map.motor_position_base = 0x210;
  map.joint_torque_base = 0x220;
  can::HandStatusAssembler assembler(map);
  can::CanCounters counters;
  for (std::size_t at = 1; at + sizeof(can_frame) <= size; at += sizeof(can_frame)) {
    can_frame frame;
    std::memcpy(&frame, data + at, sizeof frame);
    if (assembler.accept(frame) == can::HandFrameEvent::CycleComplete && assembler.lastCycle().fingers != map.fingers) std::abort();
    can::FingerCommand command;
    if (can::decodeCommand(map, frame, command, counters) && (command.finger < 0 || command.finger >= map.fingers)) std::abort();
  }
  return 0;
}
