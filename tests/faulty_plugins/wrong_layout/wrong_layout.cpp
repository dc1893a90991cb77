// A plugin compiled against a Descriptor with one member more (headers of another
// version that forgot to raise kApiVersion): the host must refuse it by its stamp,
// before it calls anything here, so the descriptor function aborts the process.
#include <cstdlib>

#include <boost/dll/alias.hpp>  // defines the aliases as Boost.DLL does, unlike IRL_PLUGIN

#include "irl/plugin.h"

namespace {

struct GrownDescriptor : irl::Descriptor {
  void* added_member = nullptr;
};

const irl::Descriptor& describe_plugin() { std::abort(); }

const irl::AbiStamp stamp{irl::kAbiMagic, irl::kApiVersion,
                          static_cast<std::uint32_t>(sizeof(GrownDescriptor)),
                          static_cast<std::uint32_t>(alignof(GrownDescriptor)),
                          irl::kAbiStamp.abi_tag};

}  // namespace

BOOST_DLL_ALIAS(describe_plugin, irl_plugin)
BOOST_DLL_ALIAS(stamp, irl_plugin_abi)
