// The out-of-line part of irl/view.h: the view's vtable and type information live in
// the host, once.
#include "irl/view.h"

namespace irl {

View::~View() = default;

}  // namespace irl
