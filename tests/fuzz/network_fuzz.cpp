// The saved affordance network reader (plugins/lib/mlp/network_file.h) on
// arbitrary files (sealed with a valid checksum unless they carry one): every problem
// must be std::runtime_error naming the file; an accepted network has the sizes it
// declares and is saved and read back unchanged.
#include <cstdlib>
#include <optional>

#include "fuzz_support.h"
#include "network_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = irl::fuzz::write_file(irl::fuzz::scratch() / "network.txt",
                                          irl::fuzz::sealed(irl::fuzz::as_text(data, size)));
  std::optional<irl::mlp::NetworkFile> loaded;
  try {
    loaded = irl::mlp::load_network(file);
  } catch (const std::runtime_error& e) {
    irl::fuzz::check_message(e.what());
    return 0;
  }
  const irl::mlp::Mlp& net = loaded->net;
  if (net.w1.rows() != net.hidden || net.w1.cols() != net.inputs + 1 ||
      net.w2.rows() != net.outputs || net.w2.cols() != net.hidden + 1 || !net.w1.allFinite() ||
      !net.w2.allFinite())
    std::abort();
  const auto copy = irl::fuzz::scratch() / "copy.txt";
  irl::mlp::save_network(copy, *loaded);
  const irl::mlp::NetworkFile again = irl::mlp::load_network(copy);
  if (again.net.w1 != net.w1 || again.net.w2 != net.w2 ||
      again.net.sigmoid_output != net.sigmoid_output ||
      again.training_hash != loaded->training_hash || again.final_mse != loaded->final_mse)
    std::abort();
  return 0;
}
