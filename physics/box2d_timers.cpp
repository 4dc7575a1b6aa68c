// Box2D 2.4's step timers, made free. b2World::Step and b2Island::Solve time their phases
// with b2Timer (gettimeofday on Linux, 45 calls a tick in a small world, 9 % of a sweep) only
// to fill b2World::GetProfile(), which nothing here reads. Debian's libbox2d is a shared
// library that calls these three members through its PLT, so the definitions below, in the
// engine library that the loader searches before libbox2d, take their place (ELF symbol
// interposition; docs/decisions.md, "Box2D's step timers"). The timers feed nothing but the
// profile, so every result is the same; the profile reads 0 ms.
#include <box2d/b2_timer.h>

b2Timer::b2Timer() { Reset(); }

void b2Timer::Reset() {
#if defined(__linux__) || defined(__APPLE__)
  m_start_sec = 0;
  m_start_usec = 0;
#endif
}

float b2Timer::GetMilliseconds() const { return 0.0f; }
