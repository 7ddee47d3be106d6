#include "app/cli.h"

int main(int argc, char** argv) {
  return teleopsim::app::RunCli(argc, argv);
}
