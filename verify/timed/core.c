/* The compiled zone-graph search: the same algorithm as search.py and zone_graph.py, in C.
 *
 * gaitnet generates the model part (guards, effects, windows, invariants, observer,
 * symmetry tables) from the compiled system's IR into model.h and compiles this file
 * with it; nothing here knows Dante II. search.py is the reference: tests check that
 * both give the same node counts and verdicts. Output is line-oriented text that
 * ccore.py reads back (docs/verification.md, "Timed verification").
 *
 * Modes: 0 = reachability with zone inclusion (safety, deadlock, sup);
 *        1 = exact zone graph (zone equality) with edges kept, then the liveness
 *            search for a reachable cycle of non-step edges that lets time diverge.
 *        2 = convex hull: one zone per discrete state, widened to the hull of every
 *            zone that reaches it; 3 = the same with edges kept (liveness).
 *        4 = hull outside an observed episode, zone inclusion inside it: the hull
 *            before an episode covers every way into it, and the exact zones while
 *            it lasts keep the clock differences that decide how long it can last.
 *
 * Episodes: NEP observed at once, each with its own tag (0: not running; leg + 1 or -1: which
 * episode runs) and, while it runs, its own observer clock after the commands' clocks, in
 * episode order. One search so measures several bounds; a state's key is its variables and
 * every episode's tag, and in mode 4 the zones are exact while any of them runs.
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
    while (nc < (need)) nc *= 2; ptr = (type *)realloc(ptr, nc * sizeof(type)); \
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

int main(int argc, char **argv) {
    int mode = argc > 1 ? atoi(argv[1]) : MODE_EXACT_INCLUSION;
    long max_states = argc > 2 ? atol(argv[2]) : 0;
    double timeout = argc > 3 ? atof(argv[3]) : 0;
    long long max_bytes = argc > 4 ? atoll(argv[4]) * 1024LL * 1024LL : 0;
    int use_sym = argc > 5 ? atoi(argv[5]) : 1;
    int stop_when_found = argc > 6 ? atoi(argv[6]) : 0;
    /* with a floor, no firing takes the fault budget below it: the sub-model of runs that use at
       most (budget - floor) faults, each of them a run of the whole model */
    int budget_floor = argc > 7 ? atoi(argv[7]) : -1;
    /* a split limit K > 0 gives up once there are K % more zones than discrete states (past a
       quarter million zones): a search whose exact part splits that much would rather not be run */
    long split_limit = argc > 9 ? atol(argv[9]) : 0;
    if (WINDOWS_AT_RUN) {   /* every command's window, read from the file argv[8] names */
        FILE *wf = argc > 8 ? fopen(argv[8], "r") : NULL;
        if (!wf) { printf("error windows: no window file given\n"); return 2; }
        for (int c = 0; c < NC; c++)
            if (fscanf(wf, "%d %d", &LO[c], &HI[c]) != 2 || LO[c] < 0 || HI[c] < LO[c] || HI[c] > (1 << 28)) {
                printf("error windows: command %d has no valid window\n", c); fclose(wf); return 2; }
        fclose(wf);
    }
    signal(SIGINT, on_signal); signal(SIGTERM, on_signal);
    t0 = now();
    lim.max_states = max_states; lim.timeout = timeout; lim.max_bytes = max_bytes; lim.split = split_limit;
    setvbuf(stdout, NULL, _IOFBF, 1 << 16);
    table_grow();

    V s[W], t[W]; uint64_t en[NCW], ent[NCW];
    uint16_t act[64], tact[64]; B z[ZCELLS], z2[ZCELLS], z3[ZCELLS];
    uint8_t legmap[NLEGS > 0 ? NLEGS : 1];
    for (int i = 0; i < W; i++) s[i] = INIT[i];
    guards(s, en);
    int na = 0, anyurg = 0;
    for (int c = 0; c < NC; c++) if ((en[c >> 6] >> (c & 63)) & 1) { if (CLK[c] && na < MAXACT) act[na++] = (uint16_t)c; else if (CLK[c]) na = MAXACT + 1; if (URG[c]) anyurg = 1; }
    if (na > MAXACT) { printf("error clocks more than %d clocks active at once\n", MAXACT); fflush(stdout); exit(5); }
    /* the initial nodes: an episode whose start holds in the initial state runs from time 0 (as the
       witness and the exported watchers take it), one node per combination of the episodes' tags */
    int8_t tg[NEPS]; memset(tg, 0, NEPS);
    {
        int8_t choice[NEPS][MAXTAGS + 1]; int nchoice[NEPS], at[NEPS];
        for (int e = 0; e < NEPS; e++) {
            nchoice[e] = 0; at[e] = 0;
            int8_t started[MAXTAGS]; int ns = 0;
            if (e < NEP) for (int q = 0; q < NOBS_TAGS[e]; q++) if (obs_init(e, OBS_TAGS[e][q], s)) started[ns++] = (int8_t)OBS_TAGS[e][q];
            if (ns && OBS_BRANCH[e]) { choice[e][nchoice[e]++] = 0; for (int q = 0; q < ns; q++) choice[e][nchoice[e]++] = started[q]; }
            else if (ns) choice[e][nchoice[e]++] = started[0];
            else choice[e][nchoice[e]++] = 0;
        }
        for (int more = 1; more; ) {
            int8_t itg[NEPS];
            for (int e = 0; e < NEPS; e++) itg[e] = choice[e][at[e]];
            for (int e = NEPS - 1; ; e--) {
                if (e < 0) { more = 0; break; }
                if (++at[e] < nchoice[e]) break;
                at[e] = 0;
            }
            int n0 = na + nrun(itg), nn = n0;
            for (int i = 0; i < (n0 + 1) * (n0 + 1); i++) z[i] = 0;
            if (!anyurg) {
                B bnd[MAXDIM]; for (int i = 0; i < n0; i++) bnd[i] = i < na ? HI[act[i]] : OBS_CAP;
                up(z, n0); upper_bounds(z, n0, bnd);
            }
            V s0[W]; memcpy(s0, s, sizeof(V) * W);
            uint16_t a0[64]; memcpy(a0, act, sizeof(uint16_t) * na);
            for (int l = 0; l < NLEGS; l++) legmap[l] = (uint8_t)l;
#if NFRAMES > 0
            if (use_sym) canonical(s0, itg, &nn, a0, z, legmap, ~0ULL);
#endif
            size_t slot;
            if (table_find(s0, itg, &slot) >= 0) continue;     /* the same node by the symmetry */
            size_t nid = add_node(s0, itg, nn, a0, na, z, -1, -1, 0, legmap);
            table[slot] = (int32_t)nid;
            if (++table_used * 2 > table_size) table_grow();
            enqueue((int32_t)nid);
        }
    }

    int32_t found[NINV + 1]; for (int k = 0; k < NINV + 1; k++) found[k] = -1;
    int32_t deadlock = -1; long sup[NEPS]; int32_t sup_node[NEPS];
    for (int e = 0; e < NEPS; e++) { sup[e] = -1; sup_node[e] = -1; }
    long transitions = 0; size_t head = 0; int complete = 1; const char *reason = "zone graph exhausted";
    int watches = NINV;
    unsigned long work = 0, next_poll = POLL_EVERY;   /* successors and chain steps: what a limit is polled by */
    int nfound = 0;

/* a limit passed: the search stops where it is, even inside an expansion, and says which (the state
   limit, a compare, at every unit of work) */
#define POLL() do { if (++work >= next_poll || (lim.max_states && (long)nodes >= lim.max_states)) { next_poll = work + POLL_EVERY; \
        const char *why = limit_passed(); if (why) { complete = 0; reason = why; goto stopped; } } } while (0)
#define LOOK(id) do { \
        const V *ls = st + (size_t)(id) * W; \
        for (int k = 0; k < NINV; k++) if (found[k] < 0 && !invariant(k, ls)) { found[k] = (int32_t)(id); nfound++; } \
        const int8_t *lt = tagv + (size_t)(id) * NEPS; int dd = zone_dim(id), row = nact[id]; \
        for (int e = 0; e < NEP; e++) if (lt[e]) { B top = zones[z_off[id] + (size_t)(++row) * (dd + 1)]; \
            if (top > sup[e]) { sup[e] = top; sup_node[e] = (int32_t)(id); } } \
    } while (0)
    for (size_t i = 0; i < nodes; i++) LOOK(i);

    int hull = (mode == MODE_HULL || mode == MODE_HULL_EDGES || mode == MODE_EXACT_IN_EPISODE);
    int keep_edges = (mode == MODE_EXACT_EQUALITY || mode == MODE_HULL_EDGES);
    int inclusion = (mode == MODE_EXACT_INCLUSION || mode == MODE_EXACT_IN_EPISODE);
    while (head < queue_len) {
        if (stop_when_found && watches && nfound == watches) { complete = 0; reason = "every watched property failed; search stopped"; break; }
        size_t id = (size_t)queue[head++];
        queued[id] = 0;
        if (!alive[id] && inclusion) continue;
        memcpy(s, st + id * W, sizeof(V) * W);
        memcpy(tg, tagv + id * NEPS, NEPS);
        na = nact[id];
        memcpy(act, acts + act_off[id], sizeof(uint16_t) * na);
        int n = na + nrun(tg), m = n + 1;
        int opos[NEPS];             /* each running episode's clock in this zone */
        for (int e = 0, p = na; e < NEPS; e++) opos[e] = (e < NEP && tg[e]) ? ++p : 0;
        memcpy(z, zones + z_off[id], sizeof(B) * m * m);
        guards(s, en);
        int16_t on[NC > 0 ? NC : 1], ton[NC > 0 ? NC : 1];
        int urg = 0, nen = enabled_list(en, on);
        for (int i = 0; i < nen; i++) if (URG[on[i]]) urg = 1;
        if (!nen && deadlock < 0) deadlock = (int32_t)id;
        int pos[NC > 0 ? NC : 1]; memset(pos, 0, sizeof(pos));     /* 0: no clock (a command enabled only after the firing) */
        for (int i = 0; i < na; i++) pos[act[i]] = i + 1;
        for (int ci = 0; ci < nen; ci++) {
            int c = on[ci];
            if (urg && !URG[c]) continue;
            const B *zc = z;        /* the zone the firing leaves from: a copy only when its lo constrains it */
            if (pos[c] && LO[c]) {
                memcpy(z2, z, sizeof(B) * m * m);
                constrain(z2, n, 0, pos[c], -LO[c]); if (empty(z2)) continue;
                zc = z2;
            }
            effect(c, s, t);
            if (budget_floor >= 0 && BUDGET >= 0 && (int)t[BUDGET] < budget_floor) continue;
            guards_after(c, t, en, ent);
            int tna = 0, turg = 0;
            int tnen = enabled_list(ent, ton);
            for (int di = 0; di < tnen; di++) { int d = ton[di]; if (CLK[d] && tna < MAXACT) tact[tna++] = (uint16_t)d; else if (CLK[d]) tna = MAXACT + 1; if (URG[d]) turg = 1; }
            if (tna > MAXACT) { printf("error clocks more than %d clocks active at once\n", MAXACT); fflush(stdout); exit(5); }
            /* each episode's tags after the firing: its running one unless it ends; else the ones that
               start (all of them and none, when it branches on which to watch) */
            int8_t choice[NEPS][MAXTAGS + 1]; int nchoice[NEPS], at[NEPS];
            for (int e = 0; e < NEPS; e++) {
                int cur = e < NEP ? tg[e] : 0;
                nchoice[e] = 0; at[e] = 0;
                if (e < NEP && cur && obs_ends(e, cur, t)) cur = 0;
                if (e < NEP && cur == 0) {
                    int8_t started[MAXTAGS]; int ns = 0;
                    for (int q = 0; q < NOBS_TAGS[e]; q++) if (obs_start(e, OBS_TAGS[e][q], c, s, t)) started[ns++] = (int8_t)OBS_TAGS[e][q];
                    if (ns && OBS_BRANCH[e]) { choice[e][nchoice[e]++] = 0; for (int q = 0; q < ns; q++) choice[e][nchoice[e]++] = started[q]; }
                    else if (ns) choice[e][nchoice[e]++] = started[0];
                }
                if (!nchoice[e]) choice[e][nchoice[e]++] = (int8_t)cur;
            }
            for (int more = 1; more; ) {
                int8_t ntg[NEPS];
                for (int e = 0; e < NEPS; e++) ntg[e] = choice[e][at[e]];
                for (int e = NEPS - 1; ; e--) {         /* the next combination (the last episode fastest) */
                    if (e < 0) { more = 0; break; }
                    if (++at[e] < nchoice[e]) break;
                    at[e] = 0;
                }
                int src[66 + NEPS], k = 1; src[0] = 0;
                for (int i = 0; i < tna; i++) src[k++] = (tact[i] != c) ? pos[tact[i]] : 0;
                for (int e = 0; e < NEP; e++) if (ntg[e]) src[k++] = (tg[e] && ntg[e] == tg[e]) ? opos[e] : 0;
                rebuild(zc, n, src, k, z3);
                int tn = k - 1;
                if (!turg) {
                    B bnd[66 + NEPS];
                    for (int i = 0; i < tna; i++) bnd[i] = HI[tact[i]];
                    for (int i = tna; i < tn; i++) bnd[i] = OBS_CAP;
                    up(z3, tn); upper_bounds(z3, tn, bnd);
                    if (empty(z3)) continue;
                }
                transitions++;
                POLL();
                V cs[W]; memcpy(cs, t, sizeof(V) * W);
                uint16_t cact[64]; memcpy(cact, tact, sizeof(uint16_t) * tna);
                int8_t ctg[NEPS]; memcpy(ctg, ntg, NEPS);
                int cn = tn;
                for (int l = 0; l < NLEGS; l++) legmap[l] = (uint8_t)l;
#if NFRAMES > 0
                if (use_sym) {
                    /* the frames the firing wrote to, and those of legs an episode began or stopped
                       watching: every other frame is as sorted as in the stored node it came from */
                    uint64_t frames = FRAME_TOUCH[c];
                    for (int e = 0; e < NEP; e++) if (tg[e] != ctg[e]) {
                        frames |= tg[e] > 0 ? FRAME_BIT(tg[e] - 1) : 0;
                        frames |= ctg[e] > 0 ? FRAME_BIT(ctg[e] - 1) : 0;
                    }
                    canonical(cs, ctg, &cn, cact, z3, legmap, frames);
                }
#endif
                size_t slot; int32_t first = table_find(cs, ctg, &slot);
                int len = (cn + 1) * (cn + 1);
                int32_t target = -1;
                if (first >= 0) {
                    int covered = 0;
                    if (hull && (mode != MODE_EXACT_IN_EPISODE || nrun(ctg) == 0)) {     /* one zone per discrete state: widen to the hull */
                        B *old = zones + z_off[first];
                        int grew = 0;
                        for (int i = 0; i < len; i++) if (z3[i] > old[i]) { old[i] = z3[i]; grew = 1; }
                        if (keep_edges) add_edge((int32_t)id, first, c);
                        if (grew) { if (!queued[first]) enqueue(first); LOOK(first); }
                        continue;
                    }
                    for (int32_t o = first; o >= 0; o = same_next[o]) {
                        POLL();
                        if (inclusion) {
                            if (alive[o] && includes(zones + z_off[o], z3, len)) { covered = 1; target = o; break; }
                        } else if (memcmp(zones + z_off[o], z3, sizeof(B) * len) == 0) { covered = 1; target = o; break; }
                    }
                    if (covered) {
                        if (keep_edges) add_edge((int32_t)id, target, c);
                        continue;
                    }
                    if (inclusion)
                        for (int32_t o = first; o >= 0; o = same_next[o]) {
                            POLL();
                            if (alive[o] && includes(z3, zones + z_off[o], len)) alive[o] = 0;
                        }
                }
                size_t nid = add_node(cs, ctg, cn, cact, tna, z3, (int32_t)id, c, depth[id] + 1, legmap);
                if (first >= 0) { same_next[nid] = same_next[first]; same_next[first] = (int32_t)nid; }
                else {
                    table[slot] = (int32_t)nid;
                    if (++table_used * 2 > table_size) table_grow();
                }
                if (keep_edges) add_edge((int32_t)id, (int32_t)nid, c);
                enqueue((int32_t)nid);
                LOOK(nid);
            }
        }
        if ((head & 65535) == 0) { fprintf(stderr, "progress %zu %d %.1f\n", nodes, depth[id], now() - t0); fflush(stderr); }
        POLL();
    }
stopped:
    double secs = now() - t0;
    printf("stats %zu %zu %ld %.3f %d %s\n", nodes, table_used, transitions, secs, complete, reason);
    for (int k = 0; k < NINV; k++) if (found[k] >= 0) print_path("found", k, (size_t)found[k]);
    if (deadlock >= 0) print_path("deadlock", 0, (size_t)deadlock);
    for (int e = 0; e < NEP; e++) if (sup_node[e] >= 0) { char what[32]; snprintf(what, sizeof what, "sup %d", e); print_path(what, sup[e], (size_t)sup_node[e]); }

    if (keep_edges && complete) {
        /* an edge that makes progress: a step, or (for a recurrence) an edge into a goal state */
#define PROGRESS(e) (STEP[e_cmd[e]] || (HAS_GOAL && goal_case(0, st + (size_t)e_to[e] * W)))
        /* liveness: Tarjan's SCCs over non-progress edges; an SCC with an edge whose command has
           lo >= 1 lets time diverge around it (each lap waits lo for that command) */
        size_t N = nodes;
        int32_t *first_e = (int32_t *)malloc(sizeof(int32_t) * N), *next_e = (int32_t *)malloc(sizeof(int32_t) * (e_len + 1));
        for (size_t i = 0; i < N; i++) first_e[i] = -1;
        for (size_t e = 0; e < e_len; e++) if (!PROGRESS(e)) { next_e[e] = first_e[e_from[e]]; first_e[e_from[e]] = (int32_t)e; }
        int32_t *index = (int32_t *)malloc(sizeof(int32_t) * N), *low = (int32_t *)malloc(sizeof(int32_t) * N);
        int32_t *comp = (int32_t *)malloc(sizeof(int32_t) * N), *stk = (int32_t *)malloc(sizeof(int32_t) * N);
        int32_t *cs_node = (int32_t *)malloc(sizeof(int32_t) * N), *cs_edge = (int32_t *)malloc(sizeof(int32_t) * N);
        uint8_t *on = (uint8_t *)calloc(N, 1);
        for (size_t i = 0; i < N; i++) { index[i] = -1; comp[i] = -1; }
        int32_t idx = 0, sp = 0, ncomp = 0, live_comp = -1; int32_t live_edge = -1;
        for (size_t root = 0; root < N; root++) {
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
                } else {
                    csp--;
                    if (csp > 0) { int32_t u = cs_node[csp - 1]; if (low[v] < low[u]) low[u] = low[v]; }
                    if (low[v] == index[v]) {
                        int32_t w;
                        do { w = stk[--sp]; on[w] = 0; comp[w] = ncomp; } while (w != v);
                        ncomp++;
                    }
                }
            }
        }
        for (size_t e = 0; e < e_len && live_comp < 0; e++) {   /* a timed edge inside one SCC */
            if (PROGRESS(e) || comp[e_from[e]] < 0 || comp[e_from[e]] != comp[e_to[e]]) continue;
            if (LO[e_cmd[e]] >= 1) { live_comp = comp[e_from[e]]; live_edge = (int32_t)e; }
        }
        if (live_comp >= 0) {
            /* the cycle: from e_to back to e_from inside the SCC (BFS), then the edge itself */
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
            /* cycle edges from src to dst, then dst -> src */
            int32_t chain[1 << 16]; int cl = 0;
            for (int32_t v = dst; v != src && cl < (1 << 16) - 1; v = e_from[prev[v]]) chain[cl++] = prev[v];
            printf("cycle %d", cl + 1);
            for (int i = cl - 1; i >= 0; i--) printf(" %d:%d", e_cmd[chain[i]], e_to[chain[i]]);
            printf(" %d:%d\n", e_cmd[live_edge], e_to[live_edge]);
            for (int i = cl - 1; i >= 0; i--) { printf("perm %d ", e_to[chain[i]]); for (int l = 0; l < NLEGS; l++) printf("%s%d", l ? "," : "", permv[(size_t)e_to[chain[i]] * NLEGS + l]); printf("\n"); }
            printf("perm %d ", e_to[live_edge]); for (int l = 0; l < NLEGS; l++) printf("%s%d", l ? "," : "", permv[(size_t)e_to[live_edge] * NLEGS + l]); printf("\n");
            printf("live 0\n");
        } else {
            /* no lap is sure to take time; a lap of commands with lo = 0 < hi may still take
               time (each fires at its deadline): the criterion cannot decide that case */
            int maybe = 0;
            for (size_t e = 0; e < e_len && !maybe; e++)
                if (!PROGRESS(e) && comp[e_from[e]] >= 0 && comp[e_from[e]] == comp[e_to[e]]
                    && CLK[e_cmd[e]] && LO[e_cmd[e]] == 0 && HI[e_cmd[e]] > 0) maybe = 1;
            printf(maybe ? "live 2\n" : "live 1\n");
        }
    }
    printf("end\n");
    return 0;
}
