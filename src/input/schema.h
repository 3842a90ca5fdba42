/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Schema walk helpers over the YAML node tree (yaml_tree.h). */
#ifndef RC_INPUT_SCHEMA_H
#define RC_INPUT_SCHEMA_H

#include "ridecomfort/vec.h"
#include "yaml_tree.h"

/// A mapping being read: its node, its key path and the keys it allows.
typedef struct {
    rc_loader *L;
    const rc_node *map;          /* NULL when absent */
    char path[256];
    const char *const *allowed;  /* NULL-terminated */
} rc_scope;

typedef enum { RC_ANY, RC_POSITIVE, RC_NONNEG } rc_sign_rule;

/// Report every key of s->map not in s->allowed (with a did-you-mean).
void rc_check_keys(rc_scope *s);
/// "a mapping", "a sequence", "null", 'text' or the string "text".
const char *rc_describe(const rc_node *n, char *buf, size_t sz);
/// Open child mapping `key` of parent and check its keys; false when absent or not a mapping.
bool rc_open_scope(rc_scope *parent, rc_scope *child, const char *key, bool required,
                   const char *const *allowed);
/// The value at key (NULL when absent); writes its key path.
const rc_node *rc_find(rc_scope *s, const char *key, char *path, size_t n);
/// Node v as a finite number obeying rule; false (and an error) otherwise.
bool rc_number_node(rc_scope *s, const rc_node *v, const char *path, rc_sign_rule rule,
                    const char *what, double *out);
/// A number at key; missing: an error if required, else def.
double rc_number(rc_scope *s, const char *key, bool required, double def, rc_sign_rule rule,
                 const char *what);
/// Whether the scope's mapping has key.
bool rc_has(rc_scope *s, const char *key);
/// A point [x, z] in m at key.
rc_vec2 rc_point2(rc_scope *s, const char *key, bool required, rc_vec2 def);
/// A scalar at key (NULL when absent or not a scalar, with an error).
const rc_node *rc_string_node(rc_scope *s, const char *key, bool required, const char *what);
/// `name`, or the file's stem when absent.
void rc_read_name(rc_scope *top, const char *path, const char *what, char *out, size_t n);
/// Text at key copied into out (an error when longer than n - 1).
void rc_text_field(rc_scope *s, const char *key, char *out, size_t n);
/// A sequence of 1 to max numbers at key; returns the count (0: absent or invalid).
int rc_number_list(rc_scope *s, const char *key, double *out, int max, rc_sign_rule rule, const char *what);
/// A sequence of up to max names (each under 64 characters) at key; returns the count.
int rc_string_list(rc_scope *s, const char *key, char (*out)[64], int max);
/// true or false at key; def when absent.
bool rc_bool_field(rc_scope *s, const char *key, bool def);

#endif
