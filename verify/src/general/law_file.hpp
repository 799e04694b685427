#pragma once
// A law library's file checked before anything loads it: a regular file, an ELF shared object of
// this process's class and machine, whole (every loadable segment and the section table inside
// the file: a truncated one would fault when mapped), whose dynamic symbols define mintime_law as
// a function and the optional entry points of law_abi.h as functions too, create and destroy both
// or neither. Read from the file's bytes (the ELF specification, System V gABI ch. 4–5), never by dlopen.

#include <string>

namespace mintime {

/// Which entry points of law_abi.h the file defines (as functions).
struct LawFileSymbols {
  bool create = false, destroy = false, time_to_go = false;
};

/// Checks `path` as above; InvalidInput naming `field` (the option the user typed) and the reason.
LawFileSymbols check_law_file(const std::string& path, const std::string& field);

}  // namespace mintime
