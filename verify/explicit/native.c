/* The compiled untimed state search: checker.py's breadth-first search, in C.
 *
 * gaitnet generates model.h (guards, effects, domains, the packing of a state into
 * 64-bit words, invariants, watched antecedents, the leg-symmetry blocks) from the
 * compiled system's IR and compiles this file with it; nothing here knows Dante II.
 * checker.py's Python search is the reference: tests check that both store the same
 * states in the same order and give the same verdicts and counterexamples.
 *
 * The state store: states are packed by their variables' domains into WORDS words
 * and kept in one array in breadth-first order (which is also the queue: the search
 * expands index head, so no frontier is stored). A state's parent is a 32-bit index
 * and the command that reached it 16 bits; the hash set is an open-addressing table
 * of 32-bit indices into the array. Depth is not stored: in breadth-first order it
 * only grows with the index, so level boundaries give it.
 *
 * Output (stdout, after the search; progress lines go to stderr, which is closed
 * first so a reader draining stderr can never block the results):
 *   stats <states> <transitions> <seconds> <depth> <exhausted> <why> <peak kB> <store bytes>
 *   found <invariant> <length> <command>...      (the path from the initial state)
 *   deadlock <length> <command>...
 *   watch <k> <depth> <length> <command>...
 *   error <words>                                 (then exit status 4)
 * why: exhausted, states, time, memory, interrupted, failed (every property failed).
 */
#define _POSIX_C_SOURCE 200809L
#include <signal.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

typedef int32_t V;

#include "model.h"

static volatile sig_atomic_t interrupted = 0;
static void on_signal(int sig) { (void)sig; interrupted = 1; }

static uint64_t *store;  static size_t store_cap;     /* WORDS words per state */
static uint32_t *parent; static uint16_t *via;
static uint32_t *table;  static size_t table_size;     /* entries: index + 1, 0 = empty */
static size_t n;

static void fail_memory(void) { printf("error out of memory after %zu states\n", n); exit(3); }

static inline uint64_t mix(uint64_t h) {
    h ^= h >> 33; h *= 0xff51afd7ed558ccdULL; h ^= h >> 33; h *= 0xc4ceb9fe1a85ec53ULL; h ^= h >> 33;
    return h;
}

static inline uint64_t hash_words(const uint64_t *p) {
    uint64_t h = 0x9E3779B97F4A7C15ULL;
    for (int i = 0; i < WORDS; i++) h = mix(h ^ p[i]) + 0x9E3779B97F4A7C15ULL * (uint64_t)(i + 1);
    return h;
}

static void table_grow(void) {
    size_t size = table_size ? table_size * 2 : (1u << 16);
    uint32_t *t = (uint32_t *)calloc(size, sizeof(uint32_t));
    if (!t) fail_memory();
    for (size_t i = 0; i < n; i++) {
        size_t k = (size_t)hash_words(store + i * WORDS) & (size - 1);
        while (t[k]) k = (k + 1) & (size - 1);
        t[k] = (uint32_t)(i + 1);
    }
    free(table);
    table = t;
    table_size = size;
}

static void store_reserve(size_t need) {
    if (need <= store_cap) return;
    size_t cap = store_cap ? store_cap * 2 : (1u << 16);
    while (cap < need) cap *= 2;
    store = (uint64_t *)realloc(store, cap * WORDS * sizeof(uint64_t));
    parent = (uint32_t *)realloc(parent, cap * sizeof(uint32_t));
    via = (uint16_t *)realloc(via, cap * sizeof(uint16_t));
    if (!store || !parent || !via) fail_memory();
    store_cap = cap;
}

/* Insert p (reached from state from by command c); 1 if it was new. */
static int insert(const uint64_t *p, uint32_t from, uint16_t c) {
    if ((n + 1) * 4 > table_size * 3) table_grow();
    size_t k = (size_t)hash_words(p) & (table_size - 1);
    while (table[k]) {
        const uint64_t *q = store + (size_t)(table[k] - 1) * WORDS;
        if (memcmp(q, p, WORDS * sizeof(uint64_t)) == 0) return 0;
        k = (k + 1) & (table_size - 1);
    }
    if (n >= 0xFFFFFFFEu) { printf("error more than 4,294,967,294 states\n"); exit(3); }
    store_reserve(n + 1);
    memcpy(store + n * WORDS, p, WORDS * sizeof(uint64_t));
    parent[n] = from;
    via[n] = c;
    table[k] = (uint32_t)(++n);
    return 1;
}

static void canonical(V *s) {
#if NFRAMES > 0
    V blocks[MAXK][BLOCKLEN], tmp[BLOCKLEN];
    for (int f = 0; f < NFRAMES; f++) {
        int k = FRAME_K[f];
        for (int i = 0; i < k; i++)
            for (int j = 0; j < BLOCKLEN; j++) blocks[i][j] = s[BLOCK[FRAME_LEGS[f][i]][j]];
        for (int i = 1; i < k; i++) {            /* insertion sort: lexicographic, stable */
            memcpy(tmp, blocks[i], sizeof tmp);
            int j = i - 1;
            while (j >= 0) {
                int cmp = 0;
                for (int x = 0; x < BLOCKLEN && !cmp; x++) cmp = (blocks[j][x] > tmp[x]) - (blocks[j][x] < tmp[x]);
                if (cmp <= 0) break;
                memcpy(blocks[j + 1], blocks[j], sizeof tmp);
                j--;
            }
            memcpy(blocks[j + 1], tmp, sizeof tmp);
        }
        for (int i = 0; i < k; i++)
            for (int j = 0; j < BLOCKLEN; j++) s[BLOCK[FRAME_LEGS[f][i]][j]] = blocks[i][j];
    }
#else
    (void)s;
#endif
}

static long peak_kb(void) {
    FILE *f = fopen("/proc/self/status", "r");
    char line[256];
    long kb = -1;
    if (!f) return -1;
    while (fgets(line, sizeof line, f))
        if (strncmp(line, "VmHWM:", 6) == 0) { kb = strtol(line + 6, NULL, 10); break; }
    fclose(f);
    return kb;
}

static long current_kb(void) {
    FILE *f = fopen("/proc/self/statm", "r");
    long pages = 0, resident = 0;
    if (!f) return 0;
    if (fscanf(f, "%ld %ld", &pages, &resident) != 2) resident = 0;
    fclose(f);
    return resident * 4;
}

static void print_path(uint32_t i) {
    size_t len = 0;
    for (uint32_t k = i; k != 0; k = parent[k]) len++;
    uint16_t *cmds = (uint16_t *)malloc((len + 1) * sizeof(uint16_t));
    size_t at = len;
    for (uint32_t k = i; k != 0; k = parent[k]) cmds[--at] = via[k];
    printf("%zu", len);
    for (size_t j = 0; j < len; j++) printf(" %u", cmds[j]);
    printf("\n");
    free(cmds);
}


/* ---------------------------------------------------------------- parse and limits
   argv: max_states, timeout (s), max_mb, symmetry, deadlock, stop when every property failed,
   mode (1: liveness) */
static struct { unsigned long long max_states; double timeout; long max_mb; int symmetry, deadlock, stop_all, mode; } opt;
static struct timespec t0;

static int parse(int argc, char **argv) {
    if (argc < 7) { printf("error usage: core max_states timeout max_mb symmetry deadlock stop_all\n"); return 2; }
    opt.max_states = strtoull(argv[1], NULL, 10);
    opt.timeout = atof(argv[2]);
    opt.max_mb = atol(argv[3]);
    opt.symmetry = atoi(argv[4]); opt.deadlock = atoi(argv[5]); opt.stop_all = atoi(argv[6]);
    opt.mode = argc > 7 ? atoi(argv[7]) : 0;
    return 0;
}

static double seconds(void) {
    struct timespec t1;
    clock_gettime(CLOCK_MONOTONIC, &t1);
    return (double)(t1.tv_sec - t0.tv_sec) + (double)(t1.tv_nsec - t0.tv_nsec) / 1e9;
}

/* after an expansion: the state limit (checked after every expansion: one stores any number of
   states, so the count can step over every multiple of the period; ``past`` states are allowed
   before it is passed), then every ``every`` expansions time and memory, then Ctrl-C; NULL while
   none has passed */
static const char *limit_passed(size_t head, size_t every, size_t past) {
    if (opt.max_states && n >= opt.max_states + past) return "states";
    if ((head & (every - 1)) == 0) {
        if (opt.timeout > 0 && seconds() > opt.timeout) return "time";
        if (opt.max_mb > 0 && current_kb() / 1024 > opt.max_mb) return "memory";
    }
    return interrupted ? "interrupted" : NULL;
}

/* command c's successor of s into t: a command that leaves a variable's domain is a compiler
   error, reported and fatal (exit 4) */
static void apply_command(int c, const V *s, V *t) {
    effect(c, s, t);
    if (!in_domain(t)) { printf("error command %d leaves a variable's domain\n", c); exit(4); }
}

/* ---------------------------------------------------------------- walk-liveness (mode 1)
 * The same algorithm as liveness.py: the full graph with its edges, Tarjan's components
 * of the edges that make no progress (a step, or for a recurrence an edge into a goal
 * state), and the first component (in Tarjan's order) with an inner edge in which every
 * command enabled in all its states labels an inner edge: a weakly fair cycle without
 * progress. Output: "live 1", or "live 0" then "stem <length> <commands>" (to the
 * component's first state in breadth-first order) and "cycle <length> <commands>" (a
 * shortest cycle back to it inside the component).
 */
#define CW ((NC + 63) / 64)

static uint32_t *edge_start, *edge_to; static uint16_t *edge_cmd;
static size_t edge_len, edge_cap;
static uint8_t *is_goal;             /* per state: the recurrence's goal holds there */

static void add_edge(uint32_t to, uint16_t c) {
    if (edge_len == edge_cap) {
        edge_cap = edge_cap ? edge_cap * 2 : (1u << 16);
        edge_to = (uint32_t *)realloc(edge_to, edge_cap * sizeof(uint32_t));
        edge_cmd = (uint16_t *)realloc(edge_cmd, edge_cap * sizeof(uint16_t));
        if (!edge_to || !edge_cmd) fail_memory();
    }
    edge_to[edge_len] = to; edge_cmd[edge_len] = c; edge_len++;
}

static uint32_t lookup(const uint64_t *p) {
    size_t k = (size_t)hash_words(p) & (table_size - 1);
    while (table[k]) {
        if (memcmp(store + (size_t)(table[k] - 1) * WORDS, p, WORDS * sizeof(uint64_t)) == 0) return table[k] - 1;
        k = (k + 1) & (table_size - 1);
    }
    return 0xFFFFFFFFu;
}

/* the whole reachable graph breadth-first, with every edge; the limit that cut it, or NULL */
static const char *build_graph(void) {
    V s[W], t[W];
    uint64_t p[WORDS];
    int16_t chosen[NC + 1];
    memcpy(s, INIT, sizeof s);
    pack(s, p);
    insert(p, 0, 0xFFFF);
    size_t head = 0, start_cap = 1024;
    edge_start = (uint32_t *)malloc(sizeof(uint32_t) * start_cap);
    while (head < n) {
        if (head + 2 > start_cap) {
            start_cap *= 2;
            edge_start = (uint32_t *)realloc(edge_start, start_cap * sizeof(uint32_t));
            if (!edge_start) fail_memory();
        }
        edge_start[head] = (uint32_t)edge_len;
        unpack(store + head * WORDS, s);
        int count = successors(s, chosen);
        for (int j = 0; j < count; j++) {
            apply_command(chosen[j], s, t);
            pack(t, p);
            uint32_t to = lookup(p);
            if (to == 0xFFFFFFFFu) { insert(p, (uint32_t)head, (uint16_t)chosen[j]); to = (uint32_t)(n - 1); }
            add_edge(to, (uint16_t)chosen[j]);
        }
        head++;
        const char *why = limit_passed(head, 4096, 1);    /* as liveness.py: more than max_states */
        if (why) return why;
    }
    edge_start[n] = (uint32_t)edge_len;
    is_goal = (uint8_t *)calloc(n ? n : 1, 1);
    if (!is_goal) fail_memory();
    if (HAS_GOAL) for (size_t i = 0; i < n; i++) { unpack(store + i * WORDS, s); is_goal[i] = (uint8_t)goal_case(0, s); }
    return NULL;
}

#define PROGRESS(e) (STEP[edge_cmd[e]] || is_goal[edge_to[e]])
static int32_t *comp;                /* each state's component, once Tarjan's algorithm has closed it */

/* is there a weakly fair cycle inside component c (its m members)? every command enabled in all
   of its states (faults excepted: the environment's) labels one of its inner edges */
static int fair_component(int32_t c, const uint32_t *members, size_t m) {
    uint64_t always[CW], taken[CW], here[CW];
    int inner = 0;
    memset(taken, 0, sizeof taken);
    for (int x = 0; x < CW; x++) always[x] = ~0ULL;
    for (size_t k = 0; k < m; k++) {
        uint32_t u = members[k];
        memset(here, 0, sizeof here);
        for (uint32_t e = edge_start[u]; e < edge_start[u + 1]; e++) {
            if (FAIR[edge_cmd[e]]) here[edge_cmd[e] / 64] |= 1ULL << (edge_cmd[e] % 64);
            if (comp[edge_to[e]] == c && !PROGRESS(e)) {
                inner = 1;
                taken[edge_cmd[e] / 64] |= 1ULL << (edge_cmd[e] % 64);
            }
        }
        for (int x = 0; x < CW; x++) always[x] &= here[x];
    }
    for (int x = 0; x < CW && inner; x++) if (always[x] & ~taken[x]) return 0;
    return inner;
}

/* the lasso: the stem to entry, then a shortest cycle from entry back to it over component c's
   inner edges (breadth-first, its scratch arrays reused) */
static void print_lasso(uint32_t entry, int32_t c, const uint32_t *members, size_t m, uint32_t *back, uint32_t *queue) {
    printf("live 0\nstem ");
    print_path(entry);
    uint16_t *bcmd = (uint16_t *)malloc(n * sizeof(uint16_t));
    for (size_t k = 0; k < m; k++) back[members[k]] = 0xFFFFFFFFu;
    size_t qh = 0, qt = 0;
    int done = 0;
    for (uint32_t from = entry; ; from = queue[qh++]) {
        for (uint32_t e = edge_start[from]; e < edge_start[from + 1] && !done; e++) {
            uint32_t w2 = edge_to[e];
            if (comp[w2] != c || PROGRESS(e) || back[w2] != 0xFFFFFFFFu) continue;
            back[w2] = from; bcmd[w2] = edge_cmd[e]; queue[qt++] = w2;
            if (w2 == entry) done = 1;
        }
        if (done || qh == qt) break;
    }
    size_t len = 0;
    uint32_t k2 = entry;
    do { len++; k2 = back[k2]; } while (k2 != entry);
    uint16_t *cyc = (uint16_t *)malloc(len * sizeof(uint16_t));
    size_t at = len;
    k2 = entry;
    do { cyc[--at] = bcmd[k2]; k2 = back[k2]; } while (k2 != entry);
    printf("cycle %zu", len);
    for (size_t j = 0; j < len; j++) printf(" %u", cyc[j]);
    printf("\n");
    free(bcmd); free(cyc);
}

/* Tarjan's algorithm, iterative, over the edges without progress; each component is tested as it
   closes, and the first fair one is printed as a lasso. 1: one was found. */
static int fair_cycle(void) {
    int32_t *index = (int32_t *)malloc(n * sizeof(int32_t)), *low = (int32_t *)malloc(n * sizeof(int32_t));
    uint8_t *on = (uint8_t *)calloc(n, 1);
    uint32_t *stack = (uint32_t *)malloc(n * sizeof(uint32_t)), *wv = (uint32_t *)malloc(n * sizeof(uint32_t));
    uint32_t *wi = (uint32_t *)malloc(n * sizeof(uint32_t)), *members = (uint32_t *)malloc(n * sizeof(uint32_t));
    comp = (int32_t *)malloc(n * sizeof(int32_t));
    if (!index || !low || !comp || !on || !stack || !wv || !wi || !members) fail_memory();
    for (size_t i = 0; i < n; i++) index[i] = -1;
    int32_t counter = 0, ncomp = 0;
    size_t sp = 0;
    for (size_t root = 0; root < n; root++) {
        if (index[root] != -1) continue;
        size_t wp = 0;
        wv[wp] = (uint32_t)root; wi[wp] = edge_start[root]; wp++;
        index[root] = low[root] = counter++;
        stack[sp++] = (uint32_t)root; on[root] = 1;
        while (wp) {
            uint32_t v = wv[wp - 1], i = wi[wp - 1];
            while (i < edge_start[v + 1] && PROGRESS(i)) i++;
            if (i < edge_start[v + 1]) {
                wi[wp - 1] = i + 1;
                uint32_t w = edge_to[i];
                if (index[w] == -1) {
                    index[w] = low[w] = counter++;
                    stack[sp++] = w; on[w] = 1;
                    wv[wp] = w; wi[wp] = edge_start[w]; wp++;
                } else if (on[w] && index[w] < low[v]) low[v] = index[w];
                continue;
            }
            wp--;
            if (wp && low[v] < low[wv[wp - 1]]) low[wv[wp - 1]] = low[v];
            if (low[v] != index[v]) continue;
            size_t m = 0;
            uint32_t w, entry = v;
            do { w = stack[--sp]; on[w] = 0; comp[w] = ncomp; members[m++] = w; if (w < entry) entry = w; } while (w != v);
            if (fair_component(ncomp, members, m)) {
                print_lasso(entry, ncomp, members, m, wv, wi);     /* the DFS is over: its arrays are free */
                return 1;
            }
            ncomp++;
        }
    }
    return 0;
}

static int liveness(void) {
    const char *why = build_graph();
    fclose(stderr);
    if (why) { printf("live 2 %s %zu\n", why, n); return 0; }
    if (!fair_cycle()) printf("live 1\n");
    printf("states %zu\n", n);
    return 0;
}

/* ---------------------------------------------------------------- the search (mode 0) */
static struct {
    long found[NINV + 1];                /* per invariant: the first state violating it, or -1 */
    long watch_at[NWATCH + 1], watch_depth[NWATCH + 1];   /* per watch: the first state where it holds */
    long dead, depth; int nfound, exhausted;
    unsigned long long transitions; const char *why;
} res;

/* a state just stored as index i at depth d: the invariants it violates, the watches it meets */
static void look(const V *s, long i, long d) {
    for (int k = 0; k < NINV; k++) if (res.found[k] < 0 && !invariant(k, s)) { res.found[k] = i; res.nfound++; }
    for (int k = 0; k < NWATCH; k++) if (res.watch_at[k] < 0 && watch(k, s)) { res.watch_at[k] = i; res.watch_depth[k] = d; }
}

static void search(void) {
    V s[W], t[W];
    uint64_t p[WORDS];
    int16_t chosen[NC + 1];
    int wanted = NINV + (opt.deadlock ? 1 : 0);
    memcpy(s, INIT, sizeof s);
    if (opt.symmetry) canonical(s);
    pack(s, p);
    insert(p, 0, 0xFFFF);
    look(s, 0, 0);
    size_t head = 0, next_level = 1;
    while (head < n) {
        if (opt.stop_all && wanted && res.nfound + (res.dead >= 0 ? 1 : 0) == wanted) { res.why = "failed"; res.exhausted = 0; return; }
        if (head == next_level) { res.depth++; next_level = n; }
        unpack(store + head * WORDS, s);
        int count = successors(s, chosen);
        res.transitions += (unsigned long long)count;
        if (count == 0 && opt.deadlock && res.dead < 0) res.dead = (long)head;
        for (int j = 0; j < count; j++) {
            apply_command(chosen[j], s, t);
            if (opt.symmetry) canonical(t);
            pack(t, p);
            if (insert(p, (uint32_t)head, (uint16_t)chosen[j])) look(t, (long)(n - 1), res.depth + 1);
        }
        head++;
        const char *why = limit_passed(head, 1024, 0);
        if (why) { res.why = why; res.exhausted = 0; return; }
        if ((head & 65535) == 0) { fprintf(stderr, "progress %zu %ld\n", n, res.depth); fflush(stderr); }
    }
}

static void report(void) {
    double secs = seconds();
    fclose(stderr);
    size_t bytes = store_cap * (WORDS * sizeof(uint64_t) + sizeof(uint32_t) + sizeof(uint16_t))
                   + table_size * sizeof(uint32_t);
    printf("stats %zu %llu %.6f %ld %d %s %ld %zu\n", n, res.transitions, secs, res.depth, res.exhausted, res.why,
           peak_kb(), bytes);
    for (int k = 0; k < NINV; k++)
        if (res.found[k] >= 0) { printf("found %d ", k); print_path((uint32_t)res.found[k]); }
    if (res.dead >= 0) { printf("deadlock "); print_path((uint32_t)res.dead); }
    for (int k = 0; k < NWATCH; k++)
        if (res.watch_at[k] >= 0) { printf("watch %d %ld ", k, res.watch_depth[k]); print_path((uint32_t)res.watch_at[k]); }
}

int main(int argc, char **argv) {
    int bad = parse(argc, argv);
    if (bad) return bad;
    signal(SIGINT, on_signal); signal(SIGTERM, on_signal);
    clock_gettime(CLOCK_MONOTONIC, &t0);
    if (opt.mode == 1) return liveness();
    for (int k = 0; k < NINV; k++) res.found[k] = -1;
    for (int k = 0; k < NWATCH; k++) res.watch_at[k] = -1;
    res.dead = -1; res.exhausted = 1; res.why = "exhausted";
    search();
    report();
    return 0;
}
