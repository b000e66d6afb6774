/* SPDX-License-Identifier: MIT */
/* Replays a corpus through a fuzz harness without libFuzzer (gcc builds, valgrind, ASan):
 * every file of every directory given, then a fixed-seed stream of random inputs.
 *   replay <dir>... [--random N] */
#include <dirent.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static int run_file(const char *path) {
    FILE *f = fopen(path, "rb");
    uint8_t buf[1 << 16];
    size_t n;
    if (!f) return 0;
    n = fread(buf, 1, sizeof buf, f);
    fclose(f);
    LLVMFuzzerTestOneInput(buf, n);
    return 1;
}

int main(int argc, char **argv) {
    int i, files = 0;
    long random = 2000, r;
    uint64_t x = 88172645463325252ull;
    for (i = 1; i < argc; ++i) {
        DIR *d;
        struct dirent *e;
        if (!strcmp(argv[i], "--random") && i + 1 < argc) { random = atol(argv[++i]); continue; }
        d = opendir(argv[i]);
        if (!d) { files += run_file(argv[i]); continue; }
        while ((e = readdir(d))) {
            char p[4096];
            if (e->d_name[0] == '.') continue;
            snprintf(p, sizeof p, "%s/%s", argv[i], e->d_name);
            files += run_file(p);
        }
        closedir(d);
    }
    for (r = 0; r < random; ++r) { /* xorshift64 inputs of 0..255 bytes */
        uint8_t buf[256];
        size_t n, k;
        x ^= x << 13; x ^= x >> 7; x ^= x << 17;
        n = (size_t)(x % 256);
        for (k = 0; k < n; ++k) { x ^= x << 13; x ^= x >> 7; x ^= x << 17; buf[k] = (uint8_t)x; }
        LLVMFuzzerTestOneInput(buf, n);
    }
    printf("replay: %d corpus files and %ld random inputs, no invariant violated\n", files, random);
    return 0;
}
