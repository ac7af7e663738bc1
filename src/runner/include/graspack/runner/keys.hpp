#pragma once
// One description of every setting of an experiment kind, read by both the
// experiment files and the command line (as packingsolver keeps one
// parameter description): each key names its section, its flag, its type,
// unit, default and one line of doc. The commands `graspack pack|grasp|tidy|
// model` build their options from it and turn the flags given into the
// definition an experiment file would hold, so every flag is a key and every
// key a flag, read by the same reader with the same checks; docs/experiments.md
// is generated from it.
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace graspack::runner {

enum class KeyType {
  text,      ///< a string
  path,      ///< a file path (in a file: relative to the experiment file)
  list,      ///< names: a comma list, or in a file an array of strings
  ranges,    ///< integers as a range list: "1-100", "1-5,7"
  integer,
  number,
  boolean,   ///< flag: a switch when the default is false (--no-x for true), else 1 or 0
  numbers,   ///< a comma list of numbers; in a file an array
  integers,  ///< a comma list or range list of integers; in a file an array
};
std::string_view name(KeyType t);
/// How a flag's value is shown in --help ("INT", "NAME[,NAME...]", ...).
std::string_view metavar(KeyType t);

struct Key {
  std::string_view section;   ///< the file's table ("" the top level, "instances", "pack", ...)
  std::string_view name;      ///< the file's key
  std::string_view flag;      ///< the command's flag, with aliases ("--stream-seed,--stream-seeds")
  KeyType type;
  std::string_view unit;      ///< "mm", "s", "grey levels", or ""
  std::string_view fallback;  ///< the default as text; "" none (absent: not set)
  std::string_view doc;       ///< one line: --help and docs/experiments.md
  std::string_view excludes = {};       ///< flags it cannot be given with (space-separated)
  std::string_view flag_fallback = {};  ///< the command's default when it differs from the file's
};

/// The first of a key's flag names ("--stream-seed").
std::string_view primary_flag(const Key& k);
/// The key's one line with its unit: "Jaw length (mm)".
std::string help_line(const Key& k);

/// The flags a command was given, by key name, as typed (switches as "true" / "false").
using FlagValues = std::map<std::string, std::string>;
/// Which flag and key a line of a definition made from flags came from.
struct FlagOfLine {
  std::string flag, key;
};

/// The experiment definition (TOML) those flags stand for, under `kind`
/// and `name`, with `output`; `flag_of_line` gets, per line of it, the flag
/// the line came from, so the reader's errors can name the flag instead of
/// the line. Throws std::invalid_argument "--flag: ..." for a value that is
/// not of the key's type.
std::string definition_from_flags(const std::string& kind, const std::vector<Key>& keys, const FlagValues& given,
                                  std::map<long, FlagOfLine>* flag_of_line);

/// The keys of every kind, with the top-level ones, in documentation order.
std::vector<Key> all_keys();

}  // namespace graspack::runner
