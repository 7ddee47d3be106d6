#include "app/cli/cli.h"

int main(int argc, char** argv) {
  return teleopsim::app::RunCli(argc, argv);
}
