/* Must fail under AddressSanitizer: a read after free (which
 * UndefinedBehaviorSanitizer does not see). Built like the sanitized test
 * programs; tests/c_programs.rs requires it to be stopped with an
 * AddressSanitizer report, which shows that the sanitized builds really
 * are instrumented and halt on an error. */
#include <stdio.h>
#include <stdlib.h>

/* Through a volatile global, so that the compiler cannot see (and warn
 * about) the use after free. */
static int *volatile kept;

int main(int argc, char **argv) {
    int *a = (int *)malloc(sizeof(int) * 4);
    int i;
    (void)argv;
    if (!a) return 0;
    for (i = 0; i < 4; i++) a[i] = i + argc;
    kept = a;
    free(a);
    printf("%d\n", kept[1]); /* read after free */
    return 0;
}
