#pragma once
// Opening user input files. std::ifstream happily "opens" a directory, a FIFO or a device and
// then fails (or blocks) on the first read, which surfaced as an internal error or a hang. Every
// reader of user files goes through here instead: anything but a regular file (symbolic links to
// one are followed) is an InputError naming the file and what it is.
#include <string>

namespace shelfplan {

// Throws InputError unless `path` names a readable regular file.
void check_input_file(const std::string& path);

// check_input_file, then the whole content.
std::string read_input_file(const std::string& path);

// "a directory", "a FIFO", "a character device", ... for messages; "missing" when absent.
std::string describe_file_type(const std::string& path, bool follow_symlinks);

}  // namespace shelfplan
