// Custom serial baud rates through Linux termios2 + BOTHER (the route DynamixelSDK's
// port_handler_linux.cpp takes for non-standard rates). Kept in its own translation unit because
// <asm/termbits.h> clashes with <termios.h>.
#include <asm/termbits.h>
#include <sys/ioctl.h>

#include <cerrno>
#include <cstring>
#include <string>

namespace turf::hal::dynamixel::detail {

/// Sets input and output speed to baud_bps with BOTHER; returns an empty string or an error.
std::string setBaudTermios2(int fd, int baud_bps) {
  struct termios2 tio {};
  if (ioctl(fd, TCGETS2, &tio) != 0) return std::string("TCGETS2: ") + std::strerror(errno);
  tio.c_cflag &= ~static_cast<tcflag_t>(CBAUD);
  tio.c_cflag |= BOTHER;
  tio.c_cflag &= ~static_cast<tcflag_t>(CBAUD << IBSHIFT);
  tio.c_cflag |= BOTHER << IBSHIFT;
  tio.c_ispeed = static_cast<speed_t>(baud_bps);
  tio.c_ospeed = static_cast<speed_t>(baud_bps);
  if (ioctl(fd, TCSETS2, &tio) != 0) return std::string("TCSETS2: ") + std::strerror(errno);
  return {};
}

}  // namespace turf::hal::dynamixel::detail
