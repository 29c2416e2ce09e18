// pthread_mutex_clocklock for the TSan build (cmake/RwSanitize.cmake links
// it into every target when RW_SANITIZE has "thread").
//
// clang 14's ThreadSanitizer (Debian 12) intercepts pthread_mutex_lock,
// trylock and timedlock but not pthread_mutex_clocklock (glibc 2.30), which
// libstdc++'s std::timed_mutex::try_lock_until calls for steady-clock
// deadlines. Debian's libfastrtps 2.9.1 locks its writers' and
// participants' timed mutexes that way (StatelessWriter::send_nts under
// RTPSParticipantImpl's send resources), so TSan never saw those locks and
// reported "unlock of an unlocked mutex" in every test that writes a
// sample. This definition in the executable comes first in symbol lookup:
// it turns the deadline on `clock` into one on CLOCK_REALTIME and calls
// pthread_mutex_timedlock, which TSan intercepts, so the lock is recorded
// and the accesses it guards are ordered. The deadline moves by the
// clocks' drift during one wait (none in practice); the lock is the same.
#include <pthread.h>
#include <time.h>

extern "C" __attribute__((visibility("default"))) int pthread_mutex_clocklock(
    pthread_mutex_t* mutex, clockid_t clock, const struct timespec* abstime) {
  if (clock == CLOCK_REALTIME) return pthread_mutex_timedlock(mutex, abstime);
  struct timespec now_clock {};
  struct timespec now_real {};
  clock_gettime(clock, &now_clock);
  clock_gettime(CLOCK_REALTIME, &now_real);
  constexpr long kNsPerS = 1000000000L;
  long long ns = (static_cast<long long>(abstime->tv_sec) - now_clock.tv_sec) * kNsPerS +
                 (abstime->tv_nsec - now_clock.tv_nsec);
  ns += static_cast<long long>(now_real.tv_sec) * kNsPerS + now_real.tv_nsec;
  struct timespec real_deadline {};
  real_deadline.tv_sec = static_cast<time_t>(ns / kNsPerS);
  real_deadline.tv_nsec = static_cast<long>(ns % kNsPerS);
  return pthread_mutex_timedlock(mutex, &real_deadline);
}
