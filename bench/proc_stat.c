/* proc_stat CMD [ARGS...]: runs CMD once and prints
 *   wall_ms=W maxrss_kb=M status=S
 * W from fork to the child's exit (monotonic clock), M the child's peak
 * resident set from wait4's rusage, S its exit status (128+N for signal N).
 * The child's stdout and stderr go to /dev/null unless PROC_STAT_KEEP is
 * set, so a run pays no terminal or pipe cost. */

#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

static double now_ms(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec * 1e3 + (double)ts.tv_nsec * 1e-6;
}

int main(int argc, char **argv)
{
  if (argc < 2) {
    fprintf(stderr, "usage: proc_stat CMD [ARGS...]\n");
    return 2;
  }
  fflush(stdout);
  double t0 = now_ms();
  pid_t pid = fork();
  if (pid < 0) {
    perror("proc_stat: fork");
    return 1;
  }
  if (pid == 0) {
    if (!getenv("PROC_STAT_KEEP")) {
      int null = open("/dev/null", O_WRONLY);
      if (null >= 0) {
        dup2(null, 1);
        dup2(null, 2);
        close(null);
      }
    }
    execvp(argv[1], argv + 1);
    perror("proc_stat: exec");
    _exit(127);
  }
  int status;
  struct rusage ru;
  if (wait4(pid, &status, 0, &ru) < 0) {
    perror("proc_stat: wait4");
    return 1;
  }
  double wall = now_ms() - t0;
  int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  printf("wall_ms=%.3f maxrss_kb=%ld status=%d\n", wall, ru.ru_maxrss, code);
  return 0;
}
