/* The compiled zone-graph search: the same algorithm as search.py and zone_graph.py, in C.
 *
 * gaitnet generates the model part (guards, effects, windows, invariants, observer,
 * symmetry tables) from the compiled system's IR into model.h and compiles this file
 * with it; nothing here knows Dante II. search.py is the reference: tests check that
 * both give the same node counts and verdicts. Output is line-oriented text that
 * ccore.py reads back (docs/verification.md, "Timed verification").
 *
 * Modes (named in modes.py, which model.h's MODE_ definitions come from):
 *   MODE_EXACT_INCLUSION: reachability with zone inclusion (safety, deadlock, sup);
 *   MODE_EXACT_EQUALITY: the exact zone graph (zone equality) with edges kept, then the
 *     liveness search for a reachable cycle of edges without progress (a step, or a goal
 *     state reached) that lets time diverge;
 *   MODE_HULL: one zone per discrete state, widened to the hull of every zone that
 *     reaches it; MODE_HULL_EDGES: the same with edges kept (liveness);
 *   MODE_EXACT_IN_EPISODE: the hull outside an observed episode, zone inclusion inside
 *     it: the hull before an episode covers every way into it, and the exact zones while
 *     it lasts keep the clock differences that decide how long it can last.
 *
 * Episodes: NEP observed at once, each with its own tag (0: not running; leg + 1 or -1: which
 * episode runs) and, while it runs, its own observer clock after the commands' clocks, in
 * episode order. One search so measures several bounds; a state's key is its variables and
 * every episode's tag, and in MODE_EXACT_IN_EPISODE the zones are exact while any of them runs.
 */
#define _POSIX_C_SOURCE 199309L   /* clock_gettime under -std=c99 */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <signal.h>

/* V, the type a state's variables are stored in, is chosen per model in model.h (the narrowest
   unsigned type that holds every domain) */
typedef int32_t B;
#define INF 1000000000
#define MAXACT 62      /* command clocks a zone holds at most */

#include "model.h"
#define NEPS (NEP > 0 ? NEP : 1)    /* tags stored per node */
#define MAXDIM (MAXACT + NEPS)      /* clocks a zone holds at most: its commands' and one an episode running */
#define ZCELLS ((MAXDIM + 1) * (MAXDIM + 1))

static volatile sig_atomic_t interrupted = 0;
static void on_signal(int sig) { (void)sig; interrupted = 1; }

/* ---------------------------------------------------------------- growable arrays */
#define GROW(ptr, cap, need, type) do { if ((need) > (cap)) { size_t nc = (cap) ? (cap) : 1024; \
    while (nc < (need)) { nc *= 2; } \
    ptr = (type *)realloc(ptr, nc * sizeof(type)); \
    if (!ptr) { printf("error out of memory\n"); exit(3); } cap = nc; } } while (0)

static V *st; static size_t st_cap;                 /* W values per node */
static int8_t *tagv; static size_t tag_cap;         /* NEPS tags per node */
static uint8_t *nact; static size_t nact_cap;
static uint64_t *act_off; static size_t act_off_cap;
static uint16_t *acts; static size_t acts_cap, acts_len;
static uint64_t *z_off; static size_t z_off_cap;
static B *zones; static size_t zones_cap, zones_len;
static int32_t *parent; static size_t parent_cap;
static int16_t *cmdv; static size_t cmd_cap;
static int32_t *depth; static size_t depth_cap;
static uint8_t *alive; static size_t alive_cap;
static int32_t *same_next; static size_t same_cap;  /* next node with the same key */
static uint8_t *permv; static size_t perm_cap;       /* per node: the leg permutation used, NLEGS bytes */
static size_t nodes;
static int32_t *queue; static size_t queue_cap, queue_len;
static uint8_t *queued; static size_t queued_cap;
static void enqueue(int32_t id) { GROW(queue, queue_cap, queue_len + 1, int32_t); queue[queue_len++] = id; GROW(queued, queued_cap, nodes, uint8_t); queued[id] = 1; }

static int32_t *table; static uint32_t *table_fp; static size_t table_size, table_used;

/* a state's key hashed eight bytes at a time (the variables are bytes or shorts: a byte-wise
   hash cost a tenth of the whole search); its high half is kept beside the slot, so a probe
   reads a stored state only when the fingerprints agree */
static uint64_t hash_key(const V *s, const int8_t *tg) {
    const unsigned char *b = (const unsigned char *)s;
    size_t len = sizeof(V) * W, i = 0;
    uint64_t seed = 7;
    for (int e = 0; e < NEPS; e++) seed = seed * 131 + (uint8_t)tg[e];
    uint64_t h = 0x9E3779B97F4A7C15ULL ^ seed;
    for (; i + 8 <= len; i += 8) {
        uint64_t w; memcpy(&w, b + i, 8);
        h = (h ^ w) * 0xFF51AFD7ED558CCDULL; h ^= h >> 32;
    }
    if (i < len) { uint64_t w = 0; memcpy(&w, b + i, len - i); h = (h ^ w) * 0xC4CEB9FE1A85EC53ULL; }
    h ^= h >> 29; h *= 0xFF51AFD7ED558CCDULL; return h ^ (h >> 32);
}

static int same_key(size_t node, const V *s, const int8_t *tg) {
    return memcmp(tagv + node * NEPS, tg, NEPS) == 0 && memcmp(st + node * W, s, sizeof(V) * W) == 0;
}

/* how many episodes run (each has an observer clock) */
static int nrun(const int8_t *tg) { int k = 0; for (int e = 0; e < NEP; e++) k += tg[e] != 0; return k; }

static void table_grow(void);

/* find the first node with this key, or -1; *slot gets the table slot */
static int32_t table_find(const V *s, const int8_t *tg, size_t *slot) {
    uint64_t h = hash_key(s, tg);
    uint32_t fp = (uint32_t)(h >> 32);
    size_t mask = table_size - 1, i = h & mask;
    while (table[i] >= 0) {
        if (table_fp[i] == fp && same_key((size_t)table[i], s, tg)) { *slot = i; return table[i]; }
        i = (i + 1) & mask;
    }
    *slot = i;
    table_fp[i] = fp;       /* the slot a new node with this key will take */
    return -1;
}

static void table_grow(void) {
    size_t old = table_size; int32_t *t = table; uint32_t *f = table_fp;
    table_size = old ? old * 2 : 1 << 16;
    table = (int32_t *)malloc(table_size * sizeof(int32_t));
    table_fp = (uint32_t *)malloc(table_size * sizeof(uint32_t));
    if (!table || !table_fp) { printf("error out of memory\n"); exit(3); }
    for (size_t i = 0; i < table_size; i++) table[i] = -1;
    for (size_t i = 0; i < old; i++) if (t[i] >= 0) {
        size_t slot; int32_t n = t[i];
        table_find(st + (size_t)n * W, tagv + (size_t)n * NEPS, &slot);
        table[slot] = n;
    }
    free(t); free(f);
}

/* ---------------------------------------------------------------- enabled commands */
/* the enabled commands in increasing order, from the guards' bits a word at a time */
static int enabled_list(const uint64_t *en, int16_t *out) {
    int k = 0;
    for (int w = 0; w < NCW; w++)
        for (uint64_t x = en[w]; x; x &= x - 1) out[k++] = (int16_t)(w * 64 + __builtin_ctzll(x));
    return k;
}

/* ---------------------------------------------------------------- zones */
static int empty(const B *z) { return z[0] < 0; }

static void up(B *z, int n) { int m = n + 1; for (int i = 1; i < m; i++) z[i * m] = INF; }

static void constrain(B *z, int n, int i, int j, B c) {
    int m = n + 1;
    if (z[i * m + j] <= c) return;
    if (z[j * m + i] < INF && z[j * m + i] + c < 0) { z[0] = -1; return; }
    B coli[MAXDIM + 1], rowj[MAXDIM + 1];
    for (int k = 0; k < m; k++) { coli[k] = z[k * m + i]; rowj[k] = z[j * m + k]; }
    for (int k = 0; k < m; k++) {
        B a = coli[k];
        if (a >= INF) continue;
        a += c;
        B *row = z + k * m;
        for (int l = 0; l < m; l++) { B b = rowj[l]; if (b < INF && a + b < row[l]) row[l] = a + b; }
    }
}

/* delay's end: every clock x_i at most bounds[i - 1], then closed. Written without branches so that
   the compiler vectorizes both loops: an INF entry plus a bound (at most 2^28, which ccore checks) stays
   inside 32 bits and above every finite value, so it never wins a minimum; row 0 (the clocks' lower
   bounds, each -lo <= 0) holds no INF in a non-empty zone */
static void upper_bounds(B *z, int n, const B *bounds) {
    int m = n + 1;
    B col[MAXDIM + 1];
    for (int k = 0; k < m; k++) {
        B best = k == 0 ? z[0] : INF;
        const B *row = z + k * m + 1;
        for (int i = 0; i < n; i++) { B v = row[i] + bounds[i]; best = v < best ? v : best; }
        col[k] = best;
    }
    if (col[0] < 0) { z[0] = -1; return; }
    for (int k = 0; k < m; k++) z[k * m] = col[k];
    for (int k = 1; k < m; k++) {
        B ck = col[k];
        B *row = z + k * m;
        for (int l = 1; l < m; l++) { B v = ck + z[l]; row[l] = v < row[l] ? v : row[l]; }
    }
}

static void rebuild(const B *z, int n, const int *src, int k, B *out) {
    int m = n + 1;
    for (int a = 0; a < k; a++) for (int b = 0; b < k; b++) out[a * k + b] = z[src[a] * m + src[b]];
}

static int includes(const B *big, const B *small, int len) {
    for (int i = 0; i < len; i++) if (small[i] > big[i]) return 0;
    return 1;
}

/* ---------------------------------------------------------------- symmetry */
#if NFRAMES > 0
static int perm_index(const int *order, int k) {   /* Lehmer code of a permutation of 0..k-1 */
    int idx = 0, used[16] = {0};
    for (int i = 0; i < k; i++) {
        int smaller = 0;
        for (int j = 0; j < order[i]; j++) if (!used[j]) smaller++;
        used[order[i]] = 1;
        int f = 1; for (int j = 2; j <= k - 1 - i; j++) f *= j;
        idx += smaller * f;
    }
    return idx;
}

/* a leg's sort key: its block's values packed most significant first, then the episodes watching
   it (a bit each), so legs compare as a few integers instead of value by value */
#define VPW (8 / (int)sizeof(V))                 /* values a key word holds */
#define KW ((BLOCKLEN + VPW - 1) / VPW + 1)
static int key_cmp(const uint64_t *a, const uint64_t *b) {
    for (int w = 0; w < KW; w++) if (a[w] != b[w]) return a[w] < b[w] ? -1 : 1;
    return 0;
}

/* canonical form: sort each frame's leg blocks (with which episodes watch the leg), rename clocks */
/* a leg's frame as a bit of a mask of frames (frames past the 64th are sorted at every firing) */
#define FRAME_BIT(leg) (LEG_FRAME[leg] >= 0 && LEG_FRAME[leg] < 64 ? 1ULL << LEG_FRAME[leg] : 0ULL)
static void canonical(V *s, int8_t *tg, int *n, uint16_t *act, B *z, uint8_t *legmap, uint64_t frames) {
    int watch[NLEGS > 0 ? NLEGS : 1];   /* per leg: the episodes watching it, a bit each */
    for (int l = 0; l < NLEGS; l++) watch[l] = 0;
    for (int e = 0; e < NEP; e++) if (tg[e] > 0) watch[tg[e] - 1] |= 1 << e;
    const int16_t *applied[NFRAMES]; int napplied = 0;   /* the frames' command permutations, in order */
    int moved = 0;
    for (int l = 0; l < NLEGS; l++) legmap[l] = (uint8_t)l;
    V copy[W]; memcpy(copy, s, sizeof(V) * W);
    for (int f = 0; f < NFRAMES; f++) {
        if (f < 64 && !((frames >> f) & 1)) continue;     /* unchanged since it was sorted */
        int k = FRAME_K[f], order[16];
        uint64_t key[16][KW];
        for (int i = 0; i < k; i++) {
            int leg = FRAME_LEGS[f][i];
            for (int w = 0; w < KW; w++) key[i][w] = 0;
            for (int q = 0; q < BLOCKLEN; q++)
                key[i][q / VPW] |= (uint64_t)copy[BLOCK[leg][q]] << (8 * sizeof(V) * (VPW - 1 - q % VPW));
            key[i][KW - 1] = (uint64_t)watch[leg];
        }
        for (int i = 0; i < k; i++) order[i] = i;
        for (int i = 1; i < k; i++) {            /* insertion sort of legs by (block, watched) */
            int cur = order[i], j = i - 1;
            while (j >= 0) {
                int cmpv = key_cmp(key[order[j]], key[cur]);
                if (cmpv <= 0) break;
                order[j + 1] = order[j]; j--;
            }
            order[j + 1] = cur;
        }
        int identity = 1;
        for (int i = 0; i < k; i++) if (order[i] != i) identity = 0;
        if (identity) continue;
        moved = 1;
        /* leg at position order[j] moves to position j */
        int pos_of[16];
        for (int j = 0; j < k; j++) pos_of[order[j]] = j;
        for (int j = 0; j < k; j++) {
            int to = FRAME_LEGS[f][j], from = FRAME_LEGS[f][order[j]];
            for (int q = 0; q < BLOCKLEN; q++) s[BLOCK[to][q]] = copy[BLOCK[from][q]];
            legmap[from] = (uint8_t)to;
        }
        applied[napplied++] = CPERM[f] + (size_t)perm_index(pos_of, k) * NC;
    }
    if (!moved) return;
    for (int e = 0; e < NEP; e++) if (tg[e] > 0) tg[e] = (int8_t)(legmap[tg[e] - 1] + 1);
    int running = nrun(tg), na = *n - running;
    int src[MAXDIM + 1], order2[MAXDIM + 1];
    uint16_t newc[64];
    for (int i = 0; i < na; i++) {              /* each clock's command, renamed by every frame's permutation */
        int c = act[i];
        for (int a = 0; a < napplied; a++) c = applied[a][c];
        newc[i] = (uint16_t)c; order2[i] = i;
    }
    for (int i = 1; i < na; i++) {              /* sort renamed clocks by command index */
        int cur = order2[i], j = i - 1;
        while (j >= 0 && newc[order2[j]] > newc[cur]) { order2[j + 1] = order2[j]; j--; }
        order2[j + 1] = cur;
    }
    int ident = 1;
    src[0] = 0;
    for (int i = 0; i < na; i++) { src[i + 1] = order2[i] + 1; if (order2[i] != i) ident = 0; }
    for (int j = 1; j <= running; j++) src[na + j] = na + j;    /* observer clocks stay in episode order */
    uint16_t sorted_c[64];
    for (int i = 0; i < na; i++) sorted_c[i] = newc[order2[i]];
    memcpy(act, sorted_c, sizeof(uint16_t) * na);
    if (!ident) {
        int m = *n + 1; B tmp[ZCELLS];
        rebuild(z, *n, src, m, tmp);
        memcpy(z, tmp, sizeof(B) * m * m);
    }
}
#endif

/* ---------------------------------------------------------------- nodes */
static size_t add_node(const V *s, const int8_t *tg, int na_total, const uint16_t *act, int nclocks, const B *z,
                       int32_t par, int cmd, int32_t dep, const uint8_t *legmap) {
    size_t id = nodes++;
    GROW(st, st_cap, nodes * W, V); memcpy(st + id * W, s, sizeof(V) * W);
    GROW(tagv, tag_cap, nodes * NEPS, int8_t); memcpy(tagv + id * NEPS, tg, NEPS);
    GROW(nact, nact_cap, nodes, uint8_t); nact[id] = (uint8_t)nclocks;
    GROW(act_off, act_off_cap, nodes, uint64_t); act_off[id] = acts_len;
    GROW(acts, acts_cap, acts_len + nclocks + 1, uint16_t); memcpy(acts + acts_len, act, sizeof(uint16_t) * nclocks);
    acts_len += nclocks;
    int m = na_total + 1;
    GROW(z_off, z_off_cap, nodes, uint64_t); z_off[id] = zones_len;
    GROW(zones, zones_cap, zones_len + (size_t)m * m, B); memcpy(zones + zones_len, z, sizeof(B) * m * m);
    zones_len += (size_t)m * m;
    GROW(parent, parent_cap, nodes, int32_t); parent[id] = par;
    GROW(cmdv, cmd_cap, nodes, int16_t); cmdv[id] = (int16_t)cmd;
    GROW(depth, depth_cap, nodes, int32_t); depth[id] = dep;
    GROW(alive, alive_cap, nodes, uint8_t); alive[id] = 1;
    GROW(same_next, same_cap, nodes, int32_t); same_next[id] = -1;
    GROW(permv, perm_cap, nodes * (NLEGS > 0 ? NLEGS : 1), uint8_t);
    for (int l = 0; l < NLEGS; l++) permv[id * NLEGS + l] = legmap ? legmap[l] : (uint8_t)l;
    return id;
}

static int zone_dim(size_t node) { return nact[node] + nrun(tagv + node * NEPS); }

/* edges of the graph, kept by MODE_EXACT_EQUALITY and MODE_HULL_EDGES (for cycles) */
static int32_t *e_from, *e_to; static int16_t *e_cmd; static size_t e_cap1, e_cap2, e_cap3, e_len;
static void add_edge(int32_t a, int32_t b, int c) {
    GROW(e_from, e_cap1, e_len + 1, int32_t); GROW(e_to, e_cap2, e_len + 1, int32_t); GROW(e_cmd, e_cap3, e_len + 1, int16_t);
    e_from[e_len] = a; e_to[e_len] = b; e_cmd[e_len] = (int16_t)c; e_len++;
}

static void print_path(const char *what, long extra, size_t node) {
    size_t len = 0; for (int64_t x = (int64_t)node; x >= 0; x = parent[x]) len++;
    int64_t *p = (int64_t *)malloc(sizeof(int64_t) * len);
    size_t k = len; for (int64_t x = (int64_t)node; x >= 0; x = parent[x]) p[--k] = x;
    printf("%s %ld %zu", what, extra, len - 1);
    for (size_t i = 1; i < len; i++) printf(" %d", cmdv[p[i]]);
    printf(" |");
    for (size_t i = 0; i < len; i++) {
        printf(" ");
        for (int l = 0; l < NLEGS; l++) printf("%s%d", l ? "," : "", permv[p[i] * NLEGS + l]);
        if (NLEGS == 0) printf("-");
    }
    printf("\n");
    free(p);
}

/* ---------------------------------------------------------------- limits
   Polled by units of work (an expansion, a successor, a step along a chain of zones with one key)
   rather than by expansions: one expansion can scan chains of any length, and a limit must still
   stop it in time. The time limit is wall time, as the caller's deadline is. */
#define POLL_EVERY 4096
static struct { long max_states; double timeout; long long max_bytes; long split; } lim;
static double t0;
static double now(void) { struct timespec ts; clock_gettime(CLOCK_MONOTONIC, &ts); return ts.tv_sec + ts.tv_nsec * 1e-9; }
static size_t bytes_held(void) {     /* every growable array at its capacity: what the process holds */
    return zones_cap * sizeof(B) + st_cap * sizeof(V) + tag_cap + acts_cap * sizeof(uint16_t)
        + nact_cap + (act_off_cap + z_off_cap) * sizeof(uint64_t) + (parent_cap + depth_cap + same_cap) * sizeof(int32_t)
        + cmd_cap * sizeof(int16_t) + alive_cap + perm_cap + queue_cap * sizeof(int32_t) + queued_cap
        + table_size * (sizeof(int32_t) + sizeof(uint32_t)) + (e_cap1 + e_cap2) * sizeof(int32_t) + e_cap3 * sizeof(int16_t);
}
static const char *limit_passed(void) {
    if (interrupted) return "interrupted (Ctrl-C)";
    if (lim.max_states && (long)nodes >= lim.max_states) return "state limit reached";
    if (lim.split > 0 && nodes >= (1 << 18) && nodes * 100 > (size_t)(100 + lim.split) * table_used)
        return "zones split past the limit";
    if (lim.timeout > 0 && now() - t0 > lim.timeout) return "time limit reached";
    if (lim.max_bytes && (long long)bytes_held() > lim.max_bytes) return "memory limit reached";
    return NULL;
}

/* ---------------------------------------------------------------- parse
   argv: mode, max_states, timeout (s), max_mb, symmetry, stop when every watched property failed,
   budget floor, the window file (a core built with WINDOWS_AT_RUN), split limit */
static struct { int mode, use_sym, stop_when_found, budget_floor, hull, keep_edges, inclusion; } opt;

#if WINDOWS_AT_RUN
static int read_windows(const char *path) {
    FILE *wf = path ? fopen(path, "r") : NULL;
    if (!wf) { printf("error windows: no window file given\n"); return 2; }
    for (int c = 0; c < NC; c++)
        if (fscanf(wf, "%d %d", &LO[c], &HI[c]) != 2 || LO[c] < 0 || HI[c] < LO[c] || HI[c] > (1 << 28)) {
            printf("error windows: command %d has no valid window\n", c); fclose(wf); return 2; }
    fclose(wf);
    return 0;
}
#else
static int read_windows(const char *path) { (void)path; return 0; }
#endif

static int parse(int argc, char **argv) {
    opt.mode = argc > 1 ? atoi(argv[1]) : MODE_EXACT_INCLUSION;
    lim.max_states = argc > 2 ? atol(argv[2]) : 0;
    lim.timeout = argc > 3 ? atof(argv[3]) : 0;
    lim.max_bytes = argc > 4 ? atoll(argv[4]) * 1024LL * 1024LL : 0;
    opt.use_sym = argc > 5 ? atoi(argv[5]) : 1;
    opt.stop_when_found = argc > 6 ? atoi(argv[6]) : 0;
    /* with a floor, no firing takes the fault budget below it: the sub-model of runs that use at
       most (budget - floor) faults, each of them a run of the whole model */
    opt.budget_floor = argc > 7 ? atoi(argv[7]) : -1;
    /* a split limit K > 0 gives up once there are K % more zones than discrete states (past a
       quarter million zones): a search whose exact part splits that much would rather not be run */
    lim.split = argc > 9 ? atol(argv[9]) : 0;
    opt.hull = opt.mode == MODE_HULL || opt.mode == MODE_HULL_EDGES || opt.mode == MODE_EXACT_IN_EPISODE;
    opt.keep_edges = opt.mode == MODE_EXACT_EQUALITY || opt.mode == MODE_HULL_EDGES;
    opt.inclusion = opt.mode == MODE_EXACT_INCLUSION || opt.mode == MODE_EXACT_IN_EPISODE;
    return WINDOWS_AT_RUN ? read_windows(argc > 8 ? argv[8] : NULL) : 0;
}

/* ---------------------------------------------------------------- what the search finds */
static struct {
    int32_t found[NINV + 1];             /* per invariant: the first node violating it, or -1 */
    int32_t deadlock;                    /* the first node without an enabled command, or -1 */
    long sup[NEPS]; int32_t sup_node[NEPS];   /* per episode: the largest observer clock and where */
    long transitions; int nfound, complete; const char *reason;
    unsigned long work, next_poll;       /* successors and chain steps: what a limit is polled by */
} res;

/* a limit passed: the search stops where it is, even inside an expansion, and says which (the
   state limit at every unit of work, the others every POLL_EVERY units) */
static int poll_stop(void) {
    if (++res.work >= res.next_poll || (lim.max_states && (long)nodes >= lim.max_states)) {
        res.next_poll = res.work + POLL_EVERY;
        const char *why = limit_passed();
        if (why) { res.complete = 0; res.reason = why; return 1; }
    }
    return 0;
}

/* a node is looked at when it is made and when its zone grows: the invariants it violates, and
   the observer clock's bound of every episode running in it */
static void look(size_t id) {
    const V *ls = st + id * W;
    for (int k = 0; k < NINV; k++) if (res.found[k] < 0 && !invariant(k, ls)) { res.found[k] = (int32_t)id; res.nfound++; }
    const int8_t *lt = tagv + id * NEPS;
    int dd = zone_dim(id), row = nact[id];
    for (int e = 0; e < NEP; e++) if (lt[e]) {
        B top = zones[z_off[id] + (size_t)(++row) * (dd + 1)];
        if (top > res.sup[e]) { res.sup[e] = top; res.sup_node[e] = (int32_t)id; }
    }
}

/* ---------------------------------------------------------------- next tags
   Each episode's possible tags in a new node: after a firing of c from s to t, its running tag
   unless it ends in t, else the tags that start (every one and none, when it branches on which to
   watch); for an initial node (c < 0, t the initial state), the tags whose start holds there. A
   node is made for every combination, the last episode's tag varying fastest. */
typedef struct { int8_t choice[NEPS][MAXTAGS + 1]; int n[NEPS], at[NEPS]; } Tags;

static void next_tags(const int8_t *tg, int c, const V *s, const V *t, Tags *x) {
    for (int e = 0; e < NEPS; e++) {
        int cur = (e < NEP && tg) ? tg[e] : 0;
        x->n[e] = 0; x->at[e] = 0;
        if (e < NEP && cur && obs_ends(e, cur, t)) cur = 0;
        if (e < NEP && cur == 0) {
            int8_t started[MAXTAGS]; int ns = 0;
            for (int q = 0; q < NOBS_TAGS[e]; q++) {
                int tag = OBS_TAGS[e][q];
                if (c < 0 ? obs_init(e, tag, t) : obs_start(e, tag, c, s, t)) started[ns++] = (int8_t)tag;
            }
            if (ns && OBS_BRANCH[e]) { x->choice[e][x->n[e]++] = 0; for (int q = 0; q < ns; q++) x->choice[e][x->n[e]++] = started[q]; }
            else if (ns) x->choice[e][x->n[e]++] = started[0];
        }
        if (!x->n[e]) x->choice[e][x->n[e]++] = (int8_t)cur;
    }
}

static void tags_now(const Tags *x, int8_t *out) { for (int e = 0; e < NEPS; e++) out[e] = x->choice[e][x->at[e]]; }

static int tags_advance(Tags *x) {      /* the next combination; 0 after the last */
    for (int e = NEPS - 1; e >= 0; e--) {
        if (++x->at[e] < x->n[e]) return 1;
        x->at[e] = 0;
    }
    return 0;
}

/* the clocks of the enabled commands that have one (in command order), and whether one is urgent */
static int active_clocks(const int16_t *on, int nen, uint16_t *act, int *urgent) {
    int na = 0;
    *urgent = 0;
    for (int i = 0; i < nen; i++) {
        int c = on[i];
        if (CLK[c]) {
            if (na == MAXACT) { printf("error clocks more than %d clocks active at once\n", MAXACT); fflush(stdout); exit(5); }
            act[na++] = (uint16_t)c;
        }
        if (URG[c]) *urgent = 1;
    }
    return na;
}

/* ---------------------------------------------------------------- initial nodes
   An episode whose start holds in the initial state runs from time 0 (as the witness and the
   exported watchers take it): one node per combination of the episodes' tags. */
static void initial_nodes(void) {
    V s[W]; uint64_t en[NCW]; int16_t on[NC > 0 ? NC : 1]; uint16_t act[64];
    for (int i = 0; i < W; i++) s[i] = (V)INIT[i];
    guards(s, en);
    int anyurg, na = active_clocks(on, enabled_list(en, on), act, &anyurg);
    Tags x; next_tags(NULL, -1, s, s, &x);
    do {
        int8_t itg[NEPS]; tags_now(&x, itg);
        int n0 = na + nrun(itg), nn = n0;
        B z[ZCELLS];
        for (int i = 0; i < (n0 + 1) * (n0 + 1); i++) z[i] = 0;
        if (!anyurg) {
            B bnd[MAXDIM]; for (int i = 0; i < n0; i++) bnd[i] = i < na ? HI[act[i]] : OBS_CAP;
            up(z, n0); upper_bounds(z, n0, bnd);
        }
        V s0[W]; memcpy(s0, s, sizeof(V) * W);
        uint16_t a0[64]; memcpy(a0, act, sizeof(uint16_t) * na);
        uint8_t legmap[NLEGS > 0 ? NLEGS : 1];
        for (int l = 0; l < NLEGS; l++) legmap[l] = (uint8_t)l;
#if NFRAMES > 0
        if (opt.use_sym) canonical(s0, itg, &nn, a0, z, legmap, ~0ULL);
#endif
        size_t slot;
        if (table_find(s0, itg, &slot) >= 0) continue;     /* the same node by the symmetry */
        size_t nid = add_node(s0, itg, nn, a0, na, z, -1, -1, 0, legmap);
        table[slot] = (int32_t)nid;
        if (++table_used * 2 > table_size) table_grow();
        enqueue((int32_t)nid);
    } while (tags_advance(&x));
}

/* ---------------------------------------------------------------- expand
   The node being expanded, as each firing from it reads it. */
static struct {
    size_t id; V s[W]; int8_t tg[NEPS]; uint64_t en[NCW];
    int na, n; uint16_t act[64];
    int opos[NEPS];                 /* each running episode's clock in the zone */
    int pos[NC > 0 ? NC : 1];       /* each command's clock in the zone (0: none) */
    B z[ZCELLS];
} from;

/* a successor's node: a new one, or one whose zone covers (inclusion), equals, or in the hull
   modes absorbs it; the edge kept where the mode keeps edges. 1: a limit stopped the search. */
static int store_successor(int c, V *cs, int8_t *ctg, int cn, uint16_t *cact, int tna, B *z3, uint8_t *legmap) {
    size_t slot; int32_t first = table_find(cs, ctg, &slot);
    int len = (cn + 1) * (cn + 1);
    if (first >= 0) {
        if (opt.hull && (opt.mode != MODE_EXACT_IN_EPISODE || nrun(ctg) == 0)) {     /* one zone per discrete state: widen to the hull */
            B *old = zones + z_off[first];
            int grew = 0;
            for (int i = 0; i < len; i++) if (z3[i] > old[i]) { old[i] = z3[i]; grew = 1; }
            if (opt.keep_edges) add_edge((int32_t)from.id, first, c);
            if (grew) { if (!queued[first]) enqueue(first); look((size_t)first); }
            return 0;
        }
        for (int32_t o = first; o >= 0; o = same_next[o]) {
            if (poll_stop()) return 1;
            int covered = opt.inclusion ? alive[o] && includes(zones + z_off[o], z3, len)
                                        : memcmp(zones + z_off[o], z3, sizeof(B) * len) == 0;
            if (covered) {
                if (opt.keep_edges) add_edge((int32_t)from.id, o, c);
                return 0;
            }
        }
        if (opt.inclusion)
            for (int32_t o = first; o >= 0; o = same_next[o]) {
                if (poll_stop()) return 1;
                if (alive[o] && includes(z3, zones + z_off[o], len)) alive[o] = 0;
            }
    }
    size_t nid = add_node(cs, ctg, cn, cact, tna, z3, (int32_t)from.id, c, depth[from.id] + 1, legmap);
    if (first >= 0) { same_next[nid] = same_next[first]; same_next[first] = (int32_t)nid; }
    else {
        table[slot] = (int32_t)nid;
        if (++table_used * 2 > table_size) table_grow();
    }
    if (opt.keep_edges) add_edge((int32_t)from.id, (int32_t)nid, c);
    enqueue((int32_t)nid);
    look(nid);
    return 0;
}

/* the successor of a firing of c (zone zc, state t) with the episodes' tags ntg: its zone is the
   clocks that stay, the new ones at 0, let time pass up to every window's hi (none past an urgent
   command); then its canonical form under the leg symmetry. 1: a limit stopped the search. */
static int successor(int c, const B *zc, const V *t, const uint16_t *tact, int tna, int turg, const int8_t *ntg) {
    B z3[ZCELLS];
    int src[66 + NEPS], k = 1; src[0] = 0;
    for (int i = 0; i < tna; i++) src[k++] = (tact[i] != c) ? from.pos[tact[i]] : 0;
    for (int e = 0; e < NEP; e++) if (ntg[e]) src[k++] = (from.tg[e] && ntg[e] == from.tg[e]) ? from.opos[e] : 0;
    rebuild(zc, from.n, src, k, z3);
    int tn = k - 1;
    if (!turg) {
        B bnd[66 + NEPS];
        for (int i = 0; i < tna; i++) bnd[i] = HI[tact[i]];
        for (int i = tna; i < tn; i++) bnd[i] = OBS_CAP;
        up(z3, tn); upper_bounds(z3, tn, bnd);
        if (empty(z3)) return 0;
    }
    res.transitions++;
    if (poll_stop()) return 1;
    V cs[W]; memcpy(cs, t, sizeof(V) * W);
    uint16_t cact[64]; memcpy(cact, tact, sizeof(uint16_t) * tna);
    int8_t ctg[NEPS]; memcpy(ctg, ntg, NEPS);
    int cn = tn;
    uint8_t legmap[NLEGS > 0 ? NLEGS : 1];
    for (int l = 0; l < NLEGS; l++) legmap[l] = (uint8_t)l;
#if NFRAMES > 0
    if (opt.use_sym) {
        /* the frames the firing wrote to, and those of legs an episode began or stopped watching:
           every other frame is as sorted as in the stored node it came from */
        uint64_t frames = FRAME_TOUCH[c];
        for (int e = 0; e < NEP; e++) if (from.tg[e] != ctg[e]) {
            frames |= from.tg[e] > 0 ? FRAME_BIT(from.tg[e] - 1) : 0;
            frames |= ctg[e] > 0 ? FRAME_BIT(ctg[e] - 1) : 0;
        }
        canonical(cs, ctg, &cn, cact, z3, legmap, frames);
    }
#endif
    return store_successor(c, cs, ctg, cn, cact, tna, z3, legmap);
}

/* a firing of c from the node: the zone where c's lo has passed, the state after it, the clocks
   the enabled commands then run, and a successor per combination of tags. 1: stopped. */
static int fire(int c) {
    const B *zc = from.z;       /* the zone the firing leaves from: a copy only when its lo constrains it */
    B z2[ZCELLS];
    if (from.pos[c] && LO[c]) {
        memcpy(z2, from.z, sizeof(B) * (from.n + 1) * (from.n + 1));
        constrain(z2, from.n, 0, from.pos[c], -LO[c]);
        if (empty(z2)) return 0;
        zc = z2;
    }
    V t[W]; effect(c, from.s, t);
    if (opt.budget_floor >= 0 && BUDGET >= 0 && (int)t[BUDGET] < opt.budget_floor) return 0;
    uint64_t ent[NCW]; guards_after(c, t, from.en, ent);
    int16_t ton[NC > 0 ? NC : 1]; uint16_t tact[64];
    int turg, tna = active_clocks(ton, enabled_list(ent, ton), tact, &turg);
    Tags x; next_tags(from.tg, c, from.s, t, &x);
    do {
        int8_t ntg[NEPS]; tags_now(&x, ntg);
        if (successor(c, zc, t, tact, tna, turg, ntg)) return 1;
    } while (tags_advance(&x));
    return 0;
}

static int expand(size_t id) {
    from.id = id;
    memcpy(from.s, st + id * W, sizeof(V) * W);
    memcpy(from.tg, tagv + id * NEPS, NEPS);
    from.na = nact[id];
    memcpy(from.act, acts + act_off[id], sizeof(uint16_t) * from.na);
    from.n = from.na + nrun(from.tg);
    for (int e = 0, p = from.na; e < NEPS; e++) from.opos[e] = (e < NEP && from.tg[e]) ? ++p : 0;
    memcpy(from.z, zones + z_off[id], sizeof(B) * (from.n + 1) * (from.n + 1));
    guards(from.s, from.en);
    int16_t on[NC > 0 ? NC : 1];
    int urg = 0, nen = enabled_list(from.en, on);
    for (int i = 0; i < nen; i++) if (URG[on[i]]) urg = 1;
    if (!nen && res.deadlock < 0) res.deadlock = (int32_t)id;
    memset(from.pos, 0, sizeof(from.pos));     /* 0: no clock (a command enabled only after the firing) */
    for (int i = 0; i < from.na; i++) from.pos[from.act[i]] = i + 1;
    for (int ci = 0; ci < nen; ci++) {
        if (urg && !URG[on[ci]]) continue;
        if (fire(on[ci])) return 1;
    }
    return 0;
}

/* ---------------------------------------------------------------- the search */
static void search(void) {
    size_t head = 0;
    while (head < queue_len) {
        if (opt.stop_when_found && NINV && res.nfound == NINV) {
            res.complete = 0; res.reason = "every watched property failed; search stopped"; return; }
        size_t id = (size_t)queue[head++];
        queued[id] = 0;
        if (!alive[id] && opt.inclusion) continue;
        if (expand(id)) return;
        if ((head & 65535) == 0) { fprintf(stderr, "progress %zu %d %.1f\n", nodes, depth[id], now() - t0); fflush(stderr); }
        if (poll_stop()) return;
    }
}

/* ---------------------------------------------------------------- report */
static void report(void) {
    double secs = now() - t0;
    printf("stats %zu %zu %ld %.3f %d %s\n", nodes, table_used, res.transitions, secs, res.complete, res.reason);
    for (int k = 0; k < NINV; k++) if (res.found[k] >= 0) print_path("found", k, (size_t)res.found[k]);
    if (res.deadlock >= 0) print_path("deadlock", 0, (size_t)res.deadlock);
    for (int e = 0; e < NEP; e++) if (res.sup_node[e] >= 0) {
        char what[32]; snprintf(what, sizeof what, "sup %d", e);
        print_path(what, res.sup[e], (size_t)res.sup_node[e]);
    }
}

/* ---------------------------------------------------------------- liveness
   Over the kept edges: Tarjan's strongly connected components of the edges that make no
   progress (a step, or for a recurrence an edge into a goal state); a component with an inner
   edge whose command has lo >= 1 lets time diverge around it (each lap waits lo for that
   command): a run that never progresses. */
static uint8_t *is_goal;                    /* per node: the recurrence's goal holds in its state */
#define PROGRESS(e) (STEP[e_cmd[e]] || is_goal[e_to[e]])
static int32_t *first_e, *next_e, *comp;    /* non-progress edges per node, as linked lists; each node's component */

static void components(void) {
    size_t N = nodes;
    is_goal = (uint8_t *)calloc(N ? N : 1, 1);     /* the goal read once per node, not once per edge */
    if (HAS_GOAL) for (size_t i = 0; i < N; i++) is_goal[i] = (uint8_t)goal_case(0, st + i * W);
    first_e = (int32_t *)malloc(sizeof(int32_t) * N); next_e = (int32_t *)malloc(sizeof(int32_t) * (e_len + 1));
    for (size_t i = 0; i < N; i++) first_e[i] = -1;
    for (size_t e = 0; e < e_len; e++) if (!PROGRESS(e)) { next_e[e] = first_e[e_from[e]]; first_e[e_from[e]] = (int32_t)e; }
    int32_t *index = (int32_t *)malloc(sizeof(int32_t) * N), *low = (int32_t *)malloc(sizeof(int32_t) * N);
    int32_t *stk = (int32_t *)malloc(sizeof(int32_t) * N);
    int32_t *cs_node = (int32_t *)malloc(sizeof(int32_t) * N), *cs_edge = (int32_t *)malloc(sizeof(int32_t) * N);
    uint8_t *on = (uint8_t *)calloc(N, 1);
    comp = (int32_t *)malloc(sizeof(int32_t) * N);
    for (size_t i = 0; i < N; i++) { index[i] = -1; comp[i] = -1; }
    int32_t idx = 0, sp = 0, ncomp = 0;
    for (size_t root = 0; root < N; root++) {            /* iterative: a call stack of (node, next edge) */
        if (index[root] >= 0) continue;
        int32_t csp = 0; cs_node[csp] = (int32_t)root; cs_edge[csp] = first_e[root]; csp++;
        index[root] = low[root] = idx++; stk[sp++] = (int32_t)root; on[root] = 1;
        while (csp > 0) {
            int32_t v = cs_node[csp - 1], e = cs_edge[csp - 1];
            if (e >= 0) {
                cs_edge[csp - 1] = next_e[e];
                int32_t w = e_to[e];
                if (index[w] < 0) {
                    index[w] = low[w] = idx++; stk[sp++] = w; on[w] = 1;
                    cs_node[csp] = w; cs_edge[csp] = first_e[w]; csp++;
                } else if (on[w] && index[w] < low[v]) low[v] = index[w];
                continue;
            }
            csp--;
            if (csp > 0) { int32_t u = cs_node[csp - 1]; if (low[v] < low[u]) low[u] = low[v]; }
            if (low[v] == index[v]) {
                int32_t w;
                do { w = stk[--sp]; on[w] = 0; comp[w] = ncomp; } while (w != v);
                ncomp++;
            }
        }
    }
    free(index); free(low); free(stk); free(cs_node); free(cs_edge); free(on);
}

static int inner(size_t e) { return !PROGRESS(e) && comp[e_from[e]] >= 0 && comp[e_from[e]] == comp[e_to[e]]; }

static void print_perm(int32_t node) {
    printf("perm %d ", node);
    for (int l = 0; l < NLEGS; l++) printf("%s%d", l ? "," : "", permv[(size_t)node * NLEGS + l]);
    printf("\n");
}

/* the lasso through a timed inner edge: the stem to its target, then inside the component back to
   its source (breadth-first), then the edge itself; each cycle node's leg permutation */
static void print_lasso(int32_t live_edge) {
    size_t N = nodes;
    int32_t live_comp = comp[e_from[live_edge]];
    int32_t src = e_to[live_edge], dst = e_from[live_edge];
    int32_t *prev = (int32_t *)malloc(sizeof(int32_t) * N); for (size_t i = 0; i < N; i++) prev[i] = -2;
    int32_t *q = (int32_t *)malloc(sizeof(int32_t) * N); size_t qh = 0, qt = 0;
    q[qt++] = src; prev[src] = -1;
    while (qh < qt && prev[dst] == -2) {
        int32_t v = q[qh++];
        for (int32_t e = first_e[v]; e >= 0; e = next_e[e]) {
            int32_t w = e_to[e];
            if (comp[w] == live_comp && prev[w] == -2) { prev[w] = e; q[qt++] = w; }
        }
    }
    if (src == dst) prev[dst] = -1;
    print_path("stem", 0, (size_t)src);
    static int32_t chain[1 << 16]; int cl = 0;
    for (int32_t v = dst; v != src && cl < (1 << 16) - 1; v = e_from[prev[v]]) chain[cl++] = prev[v];
    printf("cycle %d", cl + 1);
    for (int i = cl - 1; i >= 0; i--) printf(" %d:%d", e_cmd[chain[i]], e_to[chain[i]]);
    printf(" %d:%d\n", e_cmd[live_edge], e_to[live_edge]);
    for (int i = cl - 1; i >= 0; i--) print_perm(e_to[chain[i]]);
    print_perm(e_to[live_edge]);
    free(prev); free(q);
}

/* "live 0" with the lasso, "live 1", or "live 2": no lap is sure to take time, but a lap of commands
   with lo = 0 < hi may (each fires at its deadline), which this criterion cannot decide */
static void liveness(void) {
    components();
    for (size_t e = 0; e < e_len; e++)
        if (inner(e) && LO[e_cmd[e]] >= 1) { print_lasso((int32_t)e); printf("live 0\n"); return; }
    int maybe = 0;
    for (size_t e = 0; e < e_len && !maybe; e++)
        if (inner(e) && CLK[e_cmd[e]] && LO[e_cmd[e]] == 0 && HI[e_cmd[e]] > 0) maybe = 1;
    printf(maybe ? "live 2\n" : "live 1\n");
}

int main(int argc, char **argv) {
    int bad = parse(argc, argv);
    if (bad) return bad;
    signal(SIGINT, on_signal); signal(SIGTERM, on_signal);
    t0 = now();
    setvbuf(stdout, NULL, _IOFBF, 1 << 16);
    table_grow();
    for (int k = 0; k < NINV + 1; k++) res.found[k] = -1;
    res.deadlock = -1;
    for (int e = 0; e < NEPS; e++) { res.sup[e] = -1; res.sup_node[e] = -1; }
    res.complete = 1; res.reason = "zone graph exhausted"; res.next_poll = POLL_EVERY;
    initial_nodes();
    for (size_t i = 0; i < nodes; i++) look(i);
    search();
    report();
    if (opt.keep_edges && res.complete) liveness();
    printf("end\n");
    return 0;
}
