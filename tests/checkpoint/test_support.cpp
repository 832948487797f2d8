#include "test_support.hpp"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

namespace cosim::checkpoint_testing {

namespace fs = std::filesystem;
using output::H5File;

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("cosim_checkpoint_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

int run_program(const std::string& program, const std::string& arguments, const fs::path& dir) {
  const std::string command = "cd '" + dir.string() + "' && '" + std::string(COSIM_BINARY_DIR) + "/bin/" + program +
                              "' " + arguments + " > stdout.txt 2> stderr.txt";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::vector<unsigned char> rows(const H5File& file, const std::string& dataset, std::int64_t first, std::int64_t last) {
  const bool series = dataset.rfind("/series/", 0) == 0;
  const std::vector<std::int64_t> steps = file.read_int64s(series ? "/series/step" : "/frames/step");
  const output::Shape shape = file.dataset_shape(dataset);
  std::size_t row = 1;
  for (std::size_t k = 1; k < shape.size(); ++k) row *= shape[k];
  // Row range of frame f: [f, f + 1) per frame, or [offsets[f], offsets[f + 1]) for a ragged dataset.
  std::vector<std::int64_t> offsets;
  if (file.exists(dataset + "_offsets")) {
    offsets = file.read_int64s(dataset + "_offsets");
  } else {
    for (std::size_t f = 0; f <= steps.size(); ++f) offsets.push_back(static_cast<std::int64_t>(f));
  }
  std::vector<unsigned char> out;
  auto take = [&](const auto& values) {
    for (std::size_t f = 0; f < steps.size(); ++f) {
      if (steps[f] < first || steps[f] > last) continue;
      const auto* begin = reinterpret_cast<const unsigned char*>(values.data() + offsets[f] * row);
      const auto* end = reinterpret_cast<const unsigned char*>(values.data() + offsets[f + 1] * row);
      out.insert(out.end(), begin, end);
    }
  };
  if (file.dataset_type(dataset) == output::ElementType::kInt64) take(file.read_int64s(dataset));
  else take(file.read_doubles(dataset));
  return out;
}

std::vector<std::string> row_datasets(const H5File& file) {
  std::vector<std::string> out;
  for (const std::string group : {"/series", "/frames", "/fluid"}) {
    if (!file.exists(group)) continue;
    for (const std::string& name : file.children(group)) {
      const std::string path = group + "/" + name;
      if (!file.is_dataset(path) || name.ends_with("_offsets") || name == "frame_mesh") continue;
      out.push_back(path);
    }
  }
  return out;
}

std::int64_t last_step(const fs::path& run_file) {
  return H5File::open_read(run_file).read_int64s("/series/step").back();
}

}  // namespace cosim::checkpoint_testing
