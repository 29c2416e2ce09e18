// The terminal view (see term_view.h).
#include "term_view.h"

#include <curses.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>

#include "hazard_colors.h"
#include "term_render.h"

namespace rw::station {
namespace {

// ncurses colour pairs.
constexpr short kPairHazard0 = 1;  // .. kPairHazard0 + 3.
constexpr short kPairTitle = 5;
constexpr short kPairWarning = 6;
constexpr short kPairError = 7;
constexpr short kPairGood = 8;

// Seconds between full repaints (they paint over stray writes to the terminal).
constexpr double kRepaintS = 2.0;
// Longest wait between screen redraws (s): the view follows the model at
// most this late.
constexpr double kScreenFrameS = 0.25;

// The nearest colour of the xterm 256-colour cube (6 levels per channel).
short Cube256(int r, int g, int b) {
  static constexpr int kLevels[6] = {0, 95, 135, 175, 215, 255};
  auto nearest = [](int v) {
    int best = 0;
    for (int i = 1; i < 6; ++i) {
      if (std::abs(kLevels[i] - v) < std::abs(kLevels[best] - v)) best = i;
    }
    return best;
  };
  return static_cast<short>(16 + 36 * nearest(r) + 6 * nearest(g) + nearest(b));
}

void InitColors() {
  if (!has_colors()) return;
  start_color();
  use_default_colors();
  static constexpr short kBasic[4] = {COLOR_GREEN, COLOR_YELLOW, COLOR_MAGENTA, COLOR_RED};
  for (short k = 0; k < 4; ++k) {
    const HazardColor& c = kHazardColors[k];
    const short bg = COLORS >= 256 ? Cube256(c.r, c.g, c.b) : kBasic[k];
    // Dark text on the light backgrounds (yellow, orange), light on the dark.
    const bool light = 0.299 * c.r + 0.587 * c.g + 0.114 * c.b > 140;
    init_pair(static_cast<short>(kPairHazard0 + k), light ? COLOR_BLACK : COLOR_WHITE, bg);
  }
  init_pair(kPairTitle, -1, -1);
  init_pair(kPairWarning, COLOR_YELLOW, -1);
  init_pair(kPairError, COLOR_RED, -1);
  init_pair(kPairGood, COLOR_GREEN, -1);
}

attr_t Attr(char code) {
  switch (code) {
    case '0': case '1': case '2': case '3':
      return COLOR_PAIR(kPairHazard0 + (code - '0'));
    case kColorTitle: return COLOR_PAIR(kPairTitle) | A_BOLD;
    case kColorWarning: return COLOR_PAIR(kPairWarning) | A_BOLD;
    case kColorError: return COLOR_PAIR(kPairError) | A_BOLD;
    case kColorGood: return COLOR_PAIR(kPairGood) | A_BOLD;
    default: return A_NORMAL;
  }
}

SCREEN* g_screen = nullptr;  // The one ncurses screen (a process has one terminal).

}  // namespace

TermView::Mode TermView::AutoMode() { return isatty(STDOUT_FILENO) ? Mode::kScreen : Mode::kPlain; }

TermView::TermView(LiveModel* model, Mode mode, std::FILE* out, double period_s)
    : model_(model), mode_(mode), out_(out), period_s_(period_s) {
  if (mode_ == Mode::kScreen) {
    SCREEN* screen = g_screen == nullptr ? newterm(nullptr, out_, stdin) : nullptr;
    if (screen == nullptr) {
      std::fprintf(stderr, "rotorwash-station: the terminal (TERM=%s) cannot be drawn on; plain lines\n",
                   std::getenv("TERM") != nullptr ? std::getenv("TERM") : "");
      mode_ = Mode::kPlain;
    } else {
      g_screen = screen;
      InitColors();
      noecho();
      curs_set(0);
      nodelay(stdscr, TRUE);
      keypad(stdscr, TRUE);
    }
  }
  thread_ = std::thread([this] { mode_ == Mode::kScreen ? RunScreen() : RunPlain(); });
}

TermView::~TermView() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
  if (mode_ == Mode::kScreen) {
    endwin();
    delscreen(g_screen);
    g_screen = nullptr;
  }
  // What the run ended with stays in the terminal's scrollback or the log.
  PrintPlain(model_->Snapshot());
}

void TermView::RunScreen() {
  uint64_t seen = 0;
  auto last_repaint = std::chrono::steady_clock::now();
  const auto wait = std::chrono::milliseconds(static_cast<int>(std::min(period_s_, kScreenFrameS) * 1000));
  while (!stop_) {
    seen = model_->WaitForChange(seen, wait);
    while (getch() != ERR) {  // Resizes (KEY_RESIZE) take effect here; keys are ignored.
    }
    int h = 0, w = 0;
    getmaxyx(stdscr, h, w);
    erase();
    if (w < 20 || h < 8) {
      mvaddstr(0, 0, "terminal too small");
    } else {
      const TextFrame f = RenderScreen(model_->Snapshot(), w, h);
      for (int r = 0; r < f.height; ++r) {
        for (int c = 0; c < f.width; ++c) {
          // The bottom-right cell is skipped: writing it would scroll.
          if (r == f.height - 1 && c == f.width - 1) break;
          mvaddch(r, c, static_cast<chtype>(static_cast<unsigned char>(f.text[r][c])) | Attr(f.color[r][c]));
        }
      }
    }
    const auto now = std::chrono::steady_clock::now();
    if (std::chrono::duration<double>(now - last_repaint).count() > kRepaintS) {
      clearok(curscr, TRUE);
      last_repaint = now;
    }
    refresh();
  }
}

void TermView::RunPlain() {
  uint64_t printed = 0;
  auto next = std::chrono::steady_clock::now();
  const auto period = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(period_s_));
  while (!stop_) {
    next += period;
    while (!stop_ && std::chrono::steady_clock::now() < next) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    if (stop_) break;
    const uint64_t v = model_->version();
    if (v == printed) continue;
    printed = v;
    PrintPlain(model_->Snapshot());
  }
}

void TermView::PrintPlain(const LiveSnapshot& s) {
  for (const LiveEvent& e : s.events) {
    if (e.seq <= printed_events_) continue;
    std::fprintf(out_, "%s\n", PlainEventLine(e).c_str());
    printed_events_ = e.seq;
  }
  std::fprintf(out_, "[%.1f s] %s\n", s.rt, PlainStatusLine(s).c_str());
  std::fflush(out_);
}

}  // namespace rw::station
