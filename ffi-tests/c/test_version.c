/* The version macros of the header match the linked library. */
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "demcontact.h"

int main(void) {
    char expected[64];
    unsigned v = dc_version();
    CHECK(v == DC_VERSION_MAJOR * 10000u + DC_VERSION_MINOR * 100u + DC_VERSION_PATCH);
    sprintf(expected, "%u.%u.%u", (unsigned)DC_VERSION_MAJOR, (unsigned)DC_VERSION_MINOR,
            (unsigned)DC_VERSION_PATCH);
    CHECK(dc_version_string() != NULL);
    CHECK(strcmp(dc_version_string(), expected) == 0);
    CHECK(strcmp(dc_status_description(DC_STATUS_OK), "success") == 0);
    CHECK(strcmp(dc_status_description(12345u), "unknown status") == 0);
    printf("header %s, library %s\n", expected, dc_version_string());
    TEST_EXIT();
}
