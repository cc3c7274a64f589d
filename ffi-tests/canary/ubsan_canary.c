/* Must fail under UndefinedBehaviorSanitizer: signed integer overflow.
 * Built like the sanitized test programs; tests/c_programs.rs requires it
 * to stop with a "runtime error" report (-fno-sanitize-recover=all). */
#include <limits.h>
#include <stdio.h>

int main(int argc, char **argv) {
    volatile int x = INT_MAX - 1 + argc; /* INT_MAX */
    int y;
    (void)argv;
    y = x + 1;
    printf("%d\n", y);
    return 0;
}
