#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""results.json of a real `analyze` run validates against doc/results.schema.json
(python3-jsonschema), and a copy with I0 removed or a wrong schema_version does not.
usage: check_schema.py RIDECOMFORT SOURCE_DIR"""
import copy, json, subprocess, sys, tempfile
import jsonschema

rc, src = sys.argv[1], sys.argv[2]
schema = json.load(open(f'{src}/doc/results.schema.json'))
jsonschema.Draft7Validator.check_schema(schema)
with tempfile.TemporaryDirectory() as tmp:
    subprocess.run([rc, 'analyze', f'{src}/vehicles/scooter150.yaml', '--mission', f'{src}/vehicles/missions/urban.yaml',
                    '--mission', f'{src}/vehicles/missions/main-road.yaml', '-o', f'{tmp}/an'],
                   check=True, capture_output=True)
    res = json.load(open(f'{tmp}/an/results.json'))
v = jsonschema.Draft7Validator(schema)
errors = [e.message for e in v.iter_errors(res)]
bad = 0
for e in errors:
    print('FAIL: results.json:', e); bad = 1
broken = copy.deepcopy(res); del broken['missions'][0]['I0']
if v.is_valid(broken): print('FAIL: schema accepts a mission without I0'); bad = 1
broken = copy.deepcopy(res); broken['schema_version'] = 2
if v.is_valid(broken): print('FAIL: schema accepts schema_version 2'); bad = 1
sys.exit(bad)
