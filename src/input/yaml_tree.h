/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The YAML node tree every input schema walks: scalars, mappings and
 * sequences with their file:line:col marks, after `extends` merging. */
#ifndef RC_INPUT_YAML_TREE_H
#define RC_INPUT_YAML_TREE_H

#include <stdbool.h>
#include <stddef.h>

#include "ridecomfort/diag.h"
#include "ridecomfort/status.h"

#define RC_MAX_EXTENDS 8

/* The YAML budget: every input document (and a file with the files it
 * `extends`, together) is held to these limits, so that any input is answered
 * in bounded time and memory; each one exceeded is an error at file:line:col.
 * They are far above any real input: the largest shipped file
 * (templates/design-review.yaml) is 4.4 KB, 203 nodes, 6 levels deep, its
 * longest scalar under 600 bytes and its largest mapping 9 keys. Aliases
 * (anchors for shared tyre data) are expanded and count in full. */
#define RC_YAML_MAX_FILE_BYTES (1L << 20)    /* bytes of one file: 1 MiB */
#define RC_YAML_MAX_NODES 500000L            /* nodes after alias expansion */
#define RC_YAML_MAX_DEPTH 64                 /* nesting levels */
#define RC_YAML_MAX_SCALAR (64L << 10)       /* bytes of one scalar: 64 KiB */
#define RC_YAML_MAX_TEXT (16L << 20)         /* bytes of all scalars after alias expansion: 16 MiB */
#define RC_YAML_MAX_PAIRS 4096               /* keys of one mapping */
#define RC_MAX_ERRORS 50                     /* diagnostics kept per load; then one "too many errors" */

typedef enum { RC_N_SCALAR, RC_N_MAP, RC_N_SEQ } rc_node_type;

typedef struct rc_node rc_node;
struct rc_node {
    rc_node_type type;
    const char *file;    /* owned by the loader's file list */
    int line, col;       /* 1-based */
    char *text;          /* scalar value */
    bool plain;          /* unquoted scalar */
    int n;               /* map pairs or sequence items */
    rc_node **keys;         /* map keys (scalars) */
    rc_node **vals;         /* map values or sequence items */
    bool as_number;         /* read by the schema walk as a number */
    const char *what;       /* then the schema's description of it, "damping coefficient in N s/m" (static) */
    bool flagged;           /* an error points at this node */
};

typedef struct {
    rc_diag_list *diags;
    char **files;        /* every file name loaded, for node->file */
    int n_files;
    int errors;
    char extends[256];   /* the first file's `extends`, as written */
    long nodes;          /* nodes converted so far, aliases expanded (RC_YAML_MAX_NODES) */
    long text_bytes;     /* scalar bytes converted so far (RC_YAML_MAX_TEXT) */
    bool nomem;          /* an allocation failed: the load ends with RC_ERR_NOMEM */
} rc_loader;


/// Record an error at node `at` (NULL: no mark) and count it; after RC_MAX_ERRORS
/// one "too many errors" is kept and the rest only counted.
void rc_err(rc_loader *L, const rc_node *at, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
/// Keep a copy of a file name for the nodes that point at it.
const char *rc_intern_file(rc_loader *L, const char *path);
/// Free a node and its children; accepts NULL.
void rc_node_free(rc_node *n);
/// "path.key", or "key" at the top level.
void rc_join_path(char *out, size_t n, const char *path, const char *key);
/// Parse one YAML file into a tree (NULL and an error when it cannot be read or parsed).
rc_node *rc_yaml_parse_file(rc_loader *L, const char *path);
/// A deep copy of a tree (NULL when out of memory); file names are shared.
rc_node *rc_node_copy(const rc_node *n);
/// Parse a file and merge the files it `extends` (depth: nesting so far).
rc_node *rc_yaml_load_tree(rc_loader *L, const char *path, int depth);
/// Index of key in mapping m, or -1.
int rc_map_find(const rc_node *m, const char *key);
/// Remove pair j of a mapping, freeing it.
void rc_map_remove(rc_node *m, int j);
/// A plain null scalar ("", "~" or "null").
bool rc_is_null(const rc_node *n);
/// A path written in file `from`, resolved relative to that file's directory.
void rc_relative_to(const char *from, const char *rel, char *out, size_t n);
/// Note an allocation failure (the load then ends with RC_ERR_NOMEM); returns NULL.
void *rc_nomem(rc_loader *L);
/// The end of every load: errors decide the status; the tree and file names are freed.
rc_status rc_finish_loading(rc_loader *L, rc_node *root, const char *path, rc_status st);
/// The status of a file that could not be parsed: unreadable (no mark) or invalid.
rc_status rc_parse_status(const rc_loader *L);

#endif
