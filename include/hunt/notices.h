// Notes the library has for the person running it, which are not errors: the team parameters a
// strategy swap left out (`--strategy greedy` on a bcsla world drops r_s, tau_deg). Each
// distinct text is given once (per process, until forget_notices()), so a sweep that loads
// the same world per episode says it once. By default they go to stderr as "hunt: note: TEXT".
#pragma once

#include <functional>
#include <string>

namespace hunt {

using NoticeHandler = std::function<void(const std::string& text)>;

// Hands `text` to the handler, unless the same text was given before.
void notice(const std::string& text);

// Where notices go from now on (a null handler: stderr again); returns the previous one.
NoticeHandler set_notice_handler(NoticeHandler handler);

// Gives every text again (one command run in-process after another: each says its own).
void forget_notices();

}  // namespace hunt
