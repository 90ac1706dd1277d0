#include "tacit/teleop/input_source.hpp"

namespace tacit::teleop {

const char* to_string(InputError error) {
  switch (error) {
    case InputError::kNone:
      return "ok";
    case InputError::kDeviceGone:
      return "device gone";
    case InputError::kReadFailed:
      return "read failed";
  }
  return "unknown input error";
}

}  // namespace tacit::teleop
