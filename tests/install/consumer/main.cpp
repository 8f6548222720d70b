// Uses both exported libraries: cipher_core (load an instance) and cipher_client (a DDS client
// on an empty domain that finds no server within 100 ms).
#include <cipher/client/client.hpp>
#include <cipher/io/instance_io.hpp>

#include <cstdio>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: cipher_consumer INSTANCE\n");
    return 2;
  }
  const cipher::Problem problem = cipher::loadInstance(argv[1]);
  cipher::client::ClientOptions options;
  options.transport.domain = 125;  // unique among the tests' domains
  options.transport.udpOnly = true;
  cipher::client::Client client(options);
  const bool found = client.waitForServers(cipher::client::Millis(100));
  std::printf("robots=%zu servers=%zu found=%d\n", problem.robots.size(), client.servers().size(),
              found ? 1 : 0);
  return 0;
}
