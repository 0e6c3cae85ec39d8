// Loopback-only binding for ROS 1 nodes (README, "Network exposure"). Debian's roscpp binds its TCPROS (and UDPROS)
// server sockets to every interface whatever ROS_IP says, so a node that advertises 127.0.0.1 is still reachable
// from other hosts. This bind() wraps libc's: when the node advertises a loopback address (ROS_HOSTNAME, else
// ROS_IP, is localhost, 127.x.x.x or ::1 — roscpp's own precedence), a socket bound to the wildcard address is
// bound to the loopback address of its family instead; every other bind passes through unchanged.
// COACTIVE_BIND=all turns it off, COACTIVE_BIND=loopback forces it on.
//
// The stack's nodes link this file in (coactive_ros's coactive_bind_loopback()), so a node started any way is
// covered; libcoactive_loopback_preload.so is the same code for LD_PRELOAD (scripts/loopback_only), for nodes of
// other packages (robot_state_publisher, rviz) and for roslaunch's own master and rosout.
#include <arpa/inet.h>
#include <dlfcn.h>
#include <netinet/in.h>
#include <sys/socket.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <string>

namespace {

using BindFunction = int (*)(int, const struct sockaddr*, socklen_t);

bool isLoopbackName(const std::string& name) {
  if (name == "localhost" || name == "ip6-localhost" || name == "ip6-loopback" || name == "::1") return true;
  in_addr address{};
  return inet_pton(AF_INET, name.c_str(), &address) == 1 && (ntohl(address.s_addr) >> 24) == 127;
}

bool loopbackOnly() {
  static const bool value = [] {
    const char* mode = std::getenv("COACTIVE_BIND");
    if (mode && std::strcmp(mode, "all") == 0) return false;
    if (mode && std::strcmp(mode, "loopback") == 0) return true;
    const char* hostname = std::getenv("ROS_HOSTNAME");
    const char* ip = std::getenv("ROS_IP");
    const char* advertised = hostname && *hostname ? hostname : ip && *ip ? ip : nullptr;
    return advertised != nullptr && isLoopbackName(advertised);
  }();
  return value;
}

BindFunction realBind() {
  static const BindFunction function = reinterpret_cast<BindFunction>(dlsym(RTLD_NEXT, "bind"));
  return function;
}

}  // namespace

extern "C" int bind(int fd, const struct sockaddr* address, socklen_t length) {
  const BindFunction real = realBind();
  if (!real) {
    errno = ENOSYS;
    return -1;
  }
  if (address && loopbackOnly()) {
    if (address->sa_family == AF_INET && length >= sizeof(sockaddr_in)) {
      sockaddr_in local;
      std::memcpy(&local, address, sizeof local);
      if (local.sin_addr.s_addr == htonl(INADDR_ANY)) {
        local.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        return real(fd, reinterpret_cast<const sockaddr*>(&local), sizeof local);
      }
    } else if (address->sa_family == AF_INET6 && length >= sizeof(sockaddr_in6)) {
      sockaddr_in6 local;
      std::memcpy(&local, address, sizeof local);
      if (std::memcmp(&local.sin6_addr, &in6addr_any, sizeof(in6_addr)) == 0) {
        local.sin6_addr = in6addr_loopback;
        return real(fd, reinterpret_cast<const sockaddr*>(&local), sizeof local);
      }
    }
  }
  return real(fd, address, length);
}
