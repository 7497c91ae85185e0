// The serial vocabulary of uArm Swift Pro firmware 4.10 that the driver speaks and the emulator
// answers, written once: numbered commands "#n BODY", replies "$n ok …" or "$n E2x", the start-up
// event "@1", the position query and the queue's pause and release, and the error codes' meanings.
#pragma once

#include <string>

namespace aisketch::firmware {

inline constexpr const char* kStartupEvent = "@1";  // the board's first line after reset
inline constexpr const char* kOk = "ok";
inline constexpr const char* kQueryPosition = "P2220";  // replied "$n ok X… Y… Z…" (mm)
inline constexpr const char* kPauseQueue = "S1000 V0";  // the queue stops taking commands
inline constexpr const char* kResumeQueue = "S1000 V1";

enum class Error {
  NotRecognized = 20,
  BadParameters = 21,
  OutOfReach = 22,
  BufferFull = 23,
  PowerLost = 24,
  OperationFailed = 25,
  MotorsOff = 27
};

inline std::string code(Error e) { return std::string("E").append(std::to_string(int(e))); }

// What a reply code ("E23") means; "firmware error" for a code not listed above.
inline std::string meaning(const std::string& reply_code) {
  if (reply_code == code(Error::NotRecognized)) return "command not recognized";
  if (reply_code == code(Error::BadParameters)) return "bad parameters or line too long";
  if (reply_code == code(Error::OutOfReach)) return "target out of the arm's reach";
  if (reply_code == code(Error::BufferFull)) return "command buffer full";
  if (reply_code == code(Error::PowerLost)) return "power lost";
  if (reply_code == code(Error::OperationFailed)) return "operation failed";
  if (reply_code == code(Error::MotorsOff)) return "the motors are off";
  return "firmware error";
}

// Refusals the driver answers by resending once the arm is idle: the queue was full, or the line
// arrived garbled.
inline bool worth_resending(const std::string& reply_code) {
  return reply_code == code(Error::BufferFull) || reply_code == code(Error::NotRecognized) ||
         reply_code == code(Error::BadParameters);
}

}  // namespace aisketch::firmware
