#include "exit_codes.h"

#include "bounded_read.h"
#include "file_write.h"
#include "run_lock.h"
#include "sixmat/errors.h"

namespace sixmat {

int exit_code_of(const std::exception& e) {
  const bool bad_input =
      dynamic_cast<const InputError*>(&e) || dynamic_cast<const CheckpointError*>(&e) ||
      dynamic_cast<const OutputPathError*>(&e) || dynamic_cast<const LockError*>(&e) ||
      dynamic_cast<const FileReadError*>(&e);
  return bad_input ? kExitBadInput : kExitRuntimeFailure;
}

}  // namespace sixmat
