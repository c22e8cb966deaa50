// hominglab-cli man --out DIR: the manual pages, generated from the command table and each
// command's own --help, so a page cannot disagree with the program. One page per command
// (hominglab-cli-field.1, ...); a command with second words (experiment NAME, bench features)
// gets one section per word. The build writes them into the build tree and installs them.
#include <filesystem>
#include <ostream>
#include <sstream>

#include "commands.h"
#include "hominglab/version.h"
#include "parse.h"
#include "util/atomic_file.h"

namespace hl::cli {

namespace {

// roff text: backslashes and hyphens escaped (so options copy as ASCII), no line starting
// with a control character.
std::string roff(const std::string& text) {
  std::string out;
  bool line_start = true;
  for (char ch : text) {
    if (line_start && (ch == '.' || ch == '\'')) out += "\\&";
    if (ch == '\\')
      out += "\\e";
    else if (ch == '-')
      out += "\\-";
    else
      out += ch;
    line_start = ch == '\n';
  }
  return out;
}

std::string upper(std::string s) {
  for (char& ch : s) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  return s;
}

void verbatim(std::ostream& o, const std::string& text) {
  o << ".PP\n.nf\n" << roff(text);
  if (!text.empty() && text.back() != '\n') o << "\n";
  o << ".fi\n";
}

void footer(std::ostream& o, bool main_page) {
  o << ".SH EXIT STATUS\n"
       "0 ok, 1 runtime error, 2 usage or bad input, 128 + N interrupted by signal N (130 for Ctrl\\-C, "
       "143 for SIGTERM); an interrupted command leaves no partial output.\n"
       ".SH FILES\n"
       ".TP\n.I share/hominglab/datasets\nthe bundled sample datasets (lab\\-stereo, room\\-panorama)\n"
       ".TP\n.I share/hominglab/presets\nthe built\\-in option presets as YAML files, to copy and edit\n"
       ".SH SEE ALSO\n";
  if (main_page)
    o << "Each command's page, for example\n.BR hominglab\\-cli\\-field (1);\n"
         "the workbench, \\fBhominglab\\fR [\\fIDATASET\\fR].\n";
  else
    o << ".BR hominglab\\-cli (1)\n";
}

std::string commandPage(const CommandInfo& c) {
  std::ostringstream o;
  const std::string page = "hominglab-cli-" + c.name;
  o << ".TH " << roff(upper(page)) << " 1 \"\" \"HomingLab " << kVersion << "\" \"HomingLab Manual\"\n"
    << ".SH NAME\n"
    << roff(page) << " \\- " << roff(c.summary) << "\n"
    << ".SH SYNOPSIS\n.B hominglab\\-cli " << roff(c.name) << "\n"
    << (c.children.empty() ? "[\\fIOPTIONS\\fR]\n" : "\\fINAME\\fR [\\fIOPTIONS\\fR]\n") << ".SH DESCRIPTION\n";
  verbatim(o, commandHelp(c.name));
  for (const auto& child : c.children) {
    o << ".SH " << roff(upper(c.name + " " + child)) << "\n";
    verbatim(o, commandHelp(c.name, child));
  }
  footer(o, false);
  return o.str();
}

std::string mainPage(const std::vector<CommandInfo>& table) {
  std::ostringstream o;
  o << ".TH HOMINGLAB\\-CLI 1 \"\" \"HomingLab " << kVersion << "\" \"HomingLab Manual\"\n"
    << ".SH NAME\nhominglab\\-cli \\- batch tool for visual homing datasets\n"
    << ".SH SYNOPSIS\n.B hominglab\\-cli\n\\fICOMMAND\\fR [\\fIOPTIONS\\fR]\n"
    << ".SH DESCRIPTION\nThe batch side of HomingLab: load recorded and simulated homing datasets, match "
       "features, compute homing vectors with every method, evaluate vector fields and playback runs and "
       "reproduce the papers' experiments. Each command is described in its own page.\n"
    << ".SH COMMANDS\n";
  for (const auto& c : table) o << ".TP\n.BR hominglab\\-cli\\-" << roff(c.name) << " (1)\n" << roff(c.summary) << "\n";
  footer(o, true);
  return o.str();
}

}  // namespace

int runManual(const std::vector<std::string>& args, Io io) {
  CLI::App app{
      "Write the manual pages (roff) of hominglab-cli and of every command into a folder:\n"
      "hominglab-cli.1 and hominglab-cli-COMMAND.1, generated from the commands' own help."};
  std::string out;
  app.add_option("-o,--out", out, "output folder (created if needed)")->required();
  if (auto rc = parseArgs(app, args, io)) return *rc;
  try {
    std::filesystem::create_directories(out);
    const auto table = commandTable();
    writeFileAtomic(std::filesystem::path(out) / "hominglab-cli.1", mainPage(table));
    for (const auto& c : table)
      writeFileAtomic(std::filesystem::path(out) / ("hominglab-cli-" + c.name + ".1"), commandPage(c));
    io.err << "man: wrote " << table.size() + 1 << " pages into " << out << "\n";
    return kExitOk;
  } catch (...) {
    return reportException("man", io);
  }
}

}  // namespace hl::cli
