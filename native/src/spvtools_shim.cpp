// The spirv-tools crate exposes a fixed list of optimizer passes; SPIRV-Tools itself registers any
// pass by its command-line flag. This shim reaches that entry point (split-combined-image-sampler is
// only available this way). Declared here, defined in the SPIRV-Tools static library we link.
#include <string>
namespace spvtools {
class Optimizer {
 public:
  bool RegisterPassFromFlag(const std::string& flag);
};
}  // namespace spvtools

extern "C" int prism_register_pass_from_flag(void* optimizer, const char* flag) {
  return static_cast<spvtools::Optimizer*>(optimizer)->RegisterPassFromFlag(std::string(flag)) ? 1 : 0;
}
