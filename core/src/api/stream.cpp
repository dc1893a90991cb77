// The out-of-line part of irl/stream.h: the stream's vtable and type information live
// in the host, once.
#include "irl/stream.h"

namespace irl {

RecognizerStream::~RecognizerStream() = default;

}  // namespace irl
