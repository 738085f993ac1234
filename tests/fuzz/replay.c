/* replay.c - replays the kept fuzz inputs through the harnesses' checks in the normal build
 * (CTest demos.fuzz_replay_scenario, demos.fuzz_replay_profile): every file of
 * tests/data/fuzz/<harness>/ (the inputs that once failed, and seeds) goes through the same
 * function libFuzzer calls; a finding aborts.  Usage: fuzz_replay scenario|profile DIR. */
#include <dirent.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int fuzzScenarioOne(const uint8_t *data, size_t size);
int fuzzProfileOne(const uint8_t *data, size_t size);

int main(int argc, char **argv) {
    if (argc != 3 || (strcmp(argv[1], "scenario") != 0 && strcmp(argv[1], "profile") != 0)) {
        fprintf(stderr, "usage: fuzz_replay scenario|profile DIR\n");
        return 2;
    }
    int (*one)(const uint8_t *, size_t) =
        strcmp(argv[1], "scenario") == 0 ? fuzzScenarioOne : fuzzProfileOne;
    DIR *d = opendir(argv[2]);
    if (!d) {
        perror(argv[2]);
        return 2;
    }
    int files = 0;
    for (struct dirent *e; (e = readdir(d)) != NULL;) {
        if (e->d_name[0] == '.' || strcmp(e->d_name, "README.md") == 0) continue;
        char path[1024];
        snprintf(path, sizeof path, "%s/%s", argv[2], e->d_name);
        FILE *f = fopen(path, "rb");
        if (!f) {
            perror(path);
            closedir(d);
            return 1;
        }
        static uint8_t buf[1 << 20];
        size_t n = fread(buf, 1, sizeof buf, f);
        fclose(f);
        one(buf, n);
        printf("replayed %s (%zu bytes)\n", e->d_name, n);
        files++;
    }
    closedir(d);
    printf("%d inputs of %s replayed without a finding\n", files, argv[2]);
    return files > 0 ? 0 : 1; /* an empty folder tests nothing */
}
