#pragma once
// Progress on stderr, one behaviour for every long command. On a terminal: one line redrawn
// in place with the share done and an estimate of the time left. Elsewhere (a log file, a
// pipe): a plain line at each tenth of the work, so a log holds at most eleven. Nothing when
// quiet.
//
//   Progress progress("field", io, quiet);
//   run(JobContext(io.cancel, progress.fn()));
//   progress.done();  // ends the terminal line before the next message (the destructor too)
#include <memory>
#include <string>

#include "commands.h"

namespace hl::cli {

class Progress {
 public:
  Progress(std::string label, Io io, bool quiet);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  ProgressFn fn() const;  // for JobContext; callable from several threads
  void done();            // idempotent

 private:
  struct State;
  std::shared_ptr<State> s_;
};

// "2 min 05 s", "40 s", "1 h 12 min": a duration for people.
std::string durationText(double seconds);

}  // namespace hl::cli
