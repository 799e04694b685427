#include "atomic_file.hpp"

#include "mintime/output_transaction.hpp"

namespace mintime {

void write_file_atomically(const std::filesystem::path& path, const std::string& content) {
  OutputTransaction output;
  output.stage(path, content);
  output.commit();
}

}  // namespace mintime
