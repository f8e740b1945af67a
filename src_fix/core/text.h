// printf-style text for the core's messages (the adapters raise them with their engine's error
// call, so that both engines print the same words)
#ifndef VF_TEXT_H
#define VF_TEXT_H

#include <cstdarg>
#include <cstdio>
#include <string>

namespace vf {

#if defined(__GNUC__)
__attribute__((format(printf, 1, 2)))
#endif
inline std::string format(const char *fmt, ...)
{
  va_list ap, aq;
  va_start(ap, fmt);
  va_copy(aq, ap);
  const int n = std::vsnprintf(nullptr, 0, fmt, ap);
  va_end(ap);
  std::string s(n > 0 ? (size_t) n : 0, '\0');
  if (n > 0) std::vsnprintf(&s[0], (size_t) n + 1, fmt, aq);
  va_end(aq);
  return s;
}

}    // namespace vf

#endif
