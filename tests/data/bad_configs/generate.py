#!/usr/bin/env python3
# Writes the generated part of the bad-config corpus: NAME.yaml (a malformed parameter file) and
# NAME.expected (lines that must all appear in quadcert's error message; '#' lines are comments).
# Hand-written cases (e.g. inputs found by the fuzzer) live beside them and are not touched.
# Run: python3 tests/data/bad_configs/generate.py   (tests/apps/bad_configs_test.cc runs them all)
import os
D=os.path.dirname(os.path.abspath(__file__))
BASE='''name: bad
plant:
  J: [0.004021, 0.004021, 0.006564]
  u_max: [0.5, 0.5, 0.5]
runs:
  - {controller: fdoacm}
'''
def base(extra='', **repl):
    s=BASE
    for k,v in repl.items():
        s=s.replace(k.replace('__',' '),v) if False else s
    return s+extra
cases={}
def case(name, text, *expect, desc=''):
    assert name not in cases, name
    cases[name]=(text, expect, desc)

# --- YAML syntax
case('syntax_unclosed_flow_map', 'name: bad\nplant: {J: 1, u_max: 1\nruns: [{controller: ndi}]\n',
     'YAML syntax error', '(line ', desc='a flow mapping that is never closed')
case('syntax_unclosed_flow_seq', 'name: bad\nplant:\n  J: [1, 1, 1\n  u_max: 1\nruns: [{controller: ndi}]\n',
     'YAML syntax error', desc='a flow list that is never closed')
case('syntax_bad_indentation', 'name: bad\nplant:\n  J: 1\n   u_max: 1\nruns: [{controller: ndi}]\n',
     'YAML syntax error', 'line 4', desc='a key indented deeper than its siblings')
case('syntax_tab_indent', 'name: bad\nplant:\n\tJ: 1\n\tu_max: 1\nruns: [{controller: ndi}]\n',
     'YAML syntax error', desc='tabs are not YAML indentation')
case('syntax_unclosed_quote', BASE + 'title: "never closed\n', 'YAML syntax error: a quoted string is never closed', '(line 7, column 8)',
     desc='a double-quoted string still open at the end of the file (yaml-cpp 0.7 accepts it)')
case('syntax_unclosed_single_quote', BASE + "title: 'it''s never closed\nmetrics: {settle_band: 1}\n",
     'YAML syntax error: a quoted string is never closed', '(line 7', desc='a single-quoted string still open at the end of the file')
case('syntax_mapping_in_scalar', 'name: bad: worse\nplant: {J: 1, u_max: 1}\nruns: [{controller: ndi}]\n',
     'YAML syntax error', 'line 1', desc='"key: value: value"')
case('syntax_undefined_alias', BASE + 'title: *nowhere\n', 'YAML', desc='an alias to an anchor that does not exist')
case('empty_file', '', 'the parameter file is empty')
case('only_comments', '# nothing here\n# at all\n', 'the parameter file is empty')
case('root_is_list', '- name: bad\n- plant: {}\n', 'must be a YAML mapping of sections')
case('root_is_scalar', 'just a sentence\n', 'must be a YAML mapping of sections')
case('binary_garbage', 'name: bad\n\x00\x01\x02\xff\xfe: 1\n', 'YAML', desc='control bytes and invalid UTF-8')
# --- keys
case('unknown_top_key', BASE + 'simulaton:\n  horizon: 5\n', "simulaton: unknown key (did you mean 'simulation'?)", '(line 7, column 1)')
case('unknown_nested_key', BASE + 'controller:\n  C1: 1\n  K11: 2\n', "controller.K11: unknown key (did you mean 'K1'?)", 'line 9')
case('unknown_run_key', BASE.replace('{controller: fdoacm}', '{controller: fdoacm, dhta: observer}'),
     "runs[0].dhta: unknown key (did you mean 'dhat'?)")
case('unknown_key_far_from_any', BASE + 'plant_colour: red\n', 'plant_colour: unknown key', desc='no suggestion when nothing is close')
case('merge_key_unsupported', BASE + 'defaults: &d {horizon: 5}\nsimulation:\n  <<: *d\n', 'defaults: unknown key', 'simulation.<<: unknown key',
     desc='YAML merge keys are not part of the schema')
case('duplicate_top_key', BASE + 'name: again\n', 'name: duplicate key (first given on line 1) (line 7, column 1)')
case('duplicate_flow_key', BASE.replace('u_max: [0.5, 0.5, 0.5]', 'u_max: [0.5, 0.5, 0.5]\n  cos_theta_min: 1.0e-6\n  cos_theta_min: 1.0e-5'),
     'plant.cos_theta_min: duplicate key (first given on line 5)')
case('duplicate_key_in_flow_map', BASE.replace('{controller: fdoacm}', '{controller: fdoacm, controller: facm}'),
     'runs[0].controller: duplicate key')
case('missing_name', BASE.replace('name: bad\n', ''), 'name: required key is missing')
case('missing_plant', 'name: bad\nruns: [{controller: ndi}]\n', 'plant: required key is missing')
case('missing_runs', 'name: bad\nplant: {J: 1, u_max: 1}\n', 'runs: required key is missing')
case('missing_u_max', BASE.replace('  u_max: [0.5, 0.5, 0.5]\n', ''), 'plant.u_max: required key is missing', '(line 3')
case('missing_run_controller', BASE.replace('{controller: fdoacm}', '{dhat: zero}'), 'runs[0].controller: required key is missing')
case('non_string_key', BASE + '? [a, b]\n: 1\n', 'a key must be a plain string')
# --- types
case('plant_not_a_mapping', 'name: bad\nplant: 0.5\nruns: [{controller: ndi}]\n', 'plant = 0.5: must be a mapping of keys to values')
case('J_is_text', BASE.replace('J: [0.004021, 0.004021, 0.006564]', 'J: heavy'), 'plant.J = heavy: must be a number')
case('J_two_entries', BASE.replace('J: [0.004021, 0.004021, 0.006564]', 'J: [0.004, 0.004]'),
     'plant.J = a list of 2: must be a number or a list of 3 numbers [p, q, r]')
case('J_quoted_number', BASE.replace('J: [0.004021, 0.004021, 0.006564]', 'J: [0.004, "0.004", 0.006]'),
     'plant.J[1] = 0.004: must be a number, not a quoted string')
case('J_nested_list', BASE.replace('J: [0.004021, 0.004021, 0.006564]', 'J: [[0.004], 0.004, 0.006]'),
     'plant.J[0] = a list of 1: must be a number')
case('u_max_nan', BASE.replace('u_max: [0.5, 0.5, 0.5]', 'u_max: [0.5, .nan, 0.5]'),
     'plant.u_max[1] = .nan: must be a finite number (NaN and infinities are not allowed)', '(line 4')
case('u_max_inf', BASE.replace('u_max: [0.5, 0.5, 0.5]', 'u_max: .inf'), 'plant.u_max = .inf: must be a finite number')
case('J_negative_infinity', BASE.replace('J: [0.004021, 0.004021, 0.006564]', 'J: -.Inf'), 'plant.J = -.Inf: must be a finite number')
case('number_overflow', BASE + 'simulation:\n  horizon: 1e400\n', 'simulation.horizon = 1e400: must be a finite number within the range of a double')
case('number_with_unit', BASE + 'simulation:\n  horizon: 10s\n', 'simulation.horizon = 10s: must be a number')
case('number_decimal_comma', BASE + 'simulation:\n  horizon: 2,5\n', 'simulation.horizon = 2,5: must be a number')
case('number_empty', BASE + 'metrics:\n  settle_band: ""\n', 'metrics.settle_band', 'must be a number')
case('bool_not_bool', BASE + 'simulation:\n  sampled: {enabled: maybe}\n', 'simulation.sampled.enabled = maybe: must be true or false')
case('m_not_whole', BASE + 'controller:\n  m: 3.5\n  n: 5\n', 'controller.m = 3.5: must be a whole number')
case('m_too_large', BASE + 'controller:\n  m: 1.0e12\n  n: 5\n', 'controller.m = 1000000000000: is out of range for an integer')
case('max_steps_fraction', BASE + 'simulation:\n  integrator: {max_steps: 10.5}\n', 'simulation.integrator.max_steps = 10.5: must be a whole number')
case('runs_not_a_list', BASE.replace('runs:\n  - {controller: fdoacm}\n', 'runs: fdoacm\n'), 'runs = fdoacm: must be a list')
case('runs_empty', BASE.replace('runs:\n  - {controller: fdoacm}\n', 'runs: []\n'), 'runs = []: must list at least one run')
case('run_not_a_mapping', BASE.replace('  - {controller: fdoacm}', '  - fdoacm'), 'runs[0] = fdoacm: must be a mapping of keys to values')
case('controller_unknown', BASE.replace('{controller: fdoacm}', '{controller: pid}'),
     'runs[0].controller = pid: must be one of ndi, facm, fdoacm, ccfntsm')
case('controller_typo', BASE.replace('{controller: fdoacm}', '{controller: fdoamc}'), "(did you mean 'fdoacm'?)")
case('integrator_kind_typo', BASE + 'simulation:\n  integrator: {kind: dopri}\n',
     "simulation.integrator.kind = dopri: must be one of dopri5, rk4 (did you mean 'dopri5'?)")
case('disturbance_kind_unknown', BASE + 'disturbance:\n  kind: gusts\n', 'disturbance.kind = gusts: must be one of zero, constant, table1, knots, sines')
case('disturbance_kind_missing', BASE + 'disturbance:\n  scale: 2\n', 'disturbance.kind: required key is missing')
case('knot_values_short_row', BASE + 'disturbance:\n  kind: knots\n  knot_times: [0, 1]\n  knot_values: [[0, 0, 0], [1, 1]]\n',
     'disturbance.knot_values[1] = a list of 2: must be a list of 3 numbers [d_p, d_q, d_r]')
case('knot_values_nan', BASE + 'disturbance:\n  kind: knots\n  knot_times: [0, 1]\n  knot_values: [[0, 0, 0], [1, .nan, 1]]\n',
     'disturbance.knot_values[1][1] = .nan: must be a finite number')
case('sines_channel_bad', BASE + 'disturbance:\n  kind: sines\n  sines:\n    - {channel: x, amplitude: 1, omega: 1}\n',
     'disturbance.sines[0].channel = x: must be one of p, q, r')
case('sines_missing_omega', BASE + 'disturbance:\n  kind: sines\n  sines:\n    - {channel: p, amplitude: 1}\n',
     'disturbance.sines[0].omega: required key is missing')
case('reference_two_channels', BASE + 'reference:\n  channels:\n    - {kind: constant}\n    - {kind: constant}\n',
     'reference.channels = a list of 2: must list exactly 3 channels (phi_d, theta_d, psi_d)')
case('reference_kind_missing', BASE + 'reference:\n  channels:\n    - {kind: constant}\n    - {offset: 0.1}\n    - {kind: constant}\n',
     'reference.channels[1].kind: required key is missing')
case('fig3_c_three_numbers', BASE + 'fig3:\n  c: [4, 6, 4]\n', 'fig3.c = a list of 3: must list 4 numbers c1..c4')
# --- ranges
case('J_zero', BASE.replace('J: [0.004021, 0.004021, 0.006564]', 'J: [0.004, 0, 0.006]'), 'plant.J[1] = 0: must be a finite number > 0')
case('J_triangle_inequality', BASE.replace('J: [0.004021, 0.004021, 0.006564]', 'J: [0.001, 0.001, 0.01]'),
     'plant.J[2] = 0.01: must not exceed the sum of the other two moments (triangle inequality)')
case('u_max_negative', BASE.replace('u_max: [0.5, 0.5, 0.5]', 'u_max: -0.5'), 'plant.u_max[0] = -0.5: must be a finite number > 0')
case('cos_theta_min_out_of_range', BASE.replace('u_max: [0.5, 0.5, 0.5]', 'u_max: 0.5\n  cos_theta_min: 0.9'),
     'plant.cos_theta_min = 0.9: must lie in')
case('gain_negative', BASE + 'controller:\n  K2: [1, -1, 1]\n', 'controller.K2[1] = -1: must be a finite number > 0', '(line 8')
case('m_even', BASE + 'controller:\n  m: 98\n  n: 103\n', 'controller.m = 98: must be a positive odd integer')
case('n_negative', BASE + 'controller:\n  m: 1\n  n: -3\n', 'controller.n = -3: must be a positive odd integer')
case('m_not_below_n', BASE + 'controller:\n  m: 105\n  n: 103\n', 'controller.m = 105: must be < n = 103')
case('observer_gain_zero', BASE + 'observer:\n  k: 0\n', 'observer.k[0] = 0: must be a finite number > 0')
case('ccfntsm_gamma2_range', BASE + 'ccfntsm:\n  gamma2: 2.5\n  gamma1: 3\n', 'ccfntsm.gamma2[0] = 2.5: must lie in (1, 2)')
case('ccfntsm_rho_range', BASE + 'ccfntsm:\n  rho: 1.5\n', 'ccfntsm.rho = 1.5: must lie in (0, 1)')
case('ccfntsm_with_command_filter', BASE.replace('{controller: fdoacm}', '{controller: ccfntsm}') + 'controller:\n  command_filter: {enabled: true}\n',
     'controller.command_filter.enabled = true: the command filter applies to the NDI family only')
case('horizon_negative', BASE + 'simulation:\n  horizon: -10\n', 'simulation.horizon = -10: must lie in')
case('rtol_zero', BASE + 'simulation:\n  integrator: {rtol: 0}\n', 'simulation.integrator.rtol = 0: must lie in')
case('max_steps_zero', BASE + 'simulation:\n  integrator: {max_steps: 0}\n', 'simulation.integrator.max_steps = 0: must lie in [1, 2e9]')
case('run_integrator_bad', BASE.replace('{controller: fdoacm}', '{controller: fdoacm, integrator: {kind: rk4, dt: 0}}'),
     'runs[0].integrator.dt = 0: must lie in')
case('table1_sign_two', BASE + 'disturbance:\n  kind: table1\n  table1_sign: 2\n', 'disturbance.table1_sign = 2: must be -1 or +1')
case('knot_times_not_increasing', BASE + 'disturbance:\n  kind: knots\n  knot_times: [0, 2, 1]\n  knot_values: [[0,0,0],[1,1,1],[2,2,2]]\n',
     'disturbance.knot_times[2] = 1: knot times must increase strictly')
case('knot_rows_mismatch', BASE + 'disturbance:\n  kind: knots\n  knot_times: [0, 1, 2]\n  knot_values: [[0,0,0],[1,1,1]]\n',
     'disturbance.knot_values = 2 rows: must have one row per knot time (3)')
case('initial_theta_singular', BASE + 'initial:\n  x1: [0, 1.5707, 0]\n', 'initial.x1[1] = 1.5707: theta(0) must', '(Euler singularity)')
case('reference_pitch_singular', BASE + 'reference:\n  channels:\n    - {kind: constant}\n    - {kind: constant, offset: 1.6}\n    - {kind: constant}\n',
     'reference.channels[1]')
case('settle_band_zero', BASE + 'metrics:\n  settle_band: 0\n', 'metrics.settle_band = 0: must be a finite number > 0')
# --- cross-field / resource caps
case('fdoacm_without_observer', BASE.replace('{controller: fdoacm}', '{controller: fdoacm, dhat: zero}'),
     'runs[0].dhat = zero: fdoacm uses its observer: dhat must be observer')
case('run_listed_twice', BASE + '  - {controller: fdoacm, label: again}\n',
     'runs[1].controller = fdoacm: each controller may appear in runs only once (also in runs[0])')
case('output_rows_over_cap', BASE + 'simulation:\n  horizon: 1000\n  output_dt: 1.0e-5\n',
     'simulation.output_dt = 1e-05: horizon / output_dt = ', 'rows exceeds the cap of 5000000')
case('rk4_steps_over_max_steps', BASE + 'simulation:\n  horizon: 100\n  integrator: {kind: rk4, dt: 1.0e-7}\n',
     'simulation.integrator.dt = 1e-07: simulation.horizon / dt = 1e+09 steps exceeds simulation.integrator.max_steps = 20000000')
case('sampled_instants_over_cap', BASE + 'simulation:\n  horizon: 1000\n  sampled: {enabled: true, rate_hz: 100000}\n',
     'simulation.sampled.rate_hz = 1e+05: simulation.horizon x rate_hz = 1e+08 sample instants exceeds the cap of 1e7')
case('fig3_rows_over_cap', BASE + 'fig3:\n  horizon: 1000\n  output_dt: 1.0e-5\n', 'fig3.output_dt = 1e-05: fig3.horizon / output_dt')
case('name_with_slash', BASE.replace('name: bad', 'name: ../../etc'), 'name = ../../etc: must be 1 to 64 characters from A-Z a-z 0-9 _ - .')
case('name_not_scalar', BASE.replace('name: bad', 'name: [a, b]'), 'name = a list of 2: must be a string')
case('many_problems_at_once', '''name: bad
plant:
  J: [0.004, -1, 0.006]
  u_max: .nan
  cos_theta_min: 2
controller:
  m: 4
  n: 3
  K9: 1
runs:
  - {controller: fdoacm, dhat: zero}
  - {controller: lqr}
simulation:
  horizon: 0
''', '9 problems in the input', 'controller.m = 4: must be < n = 3', 'plant.J[1] = -1', 'plant.u_max = .nan', 'plant.cos_theta_min = 2', 'controller.m = 4: must be a positive odd integer',
     "controller.K9: unknown key", 'runs[0].dhat = zero', 'runs[1].controller = lqr', 'simulation.horizon = 0', desc='every problem in one report')

os.makedirs(D, exist_ok=True)
for name,(text,expect,desc) in sorted(cases.items()):
    with open(os.path.join(D,name+'.yaml'),'wb') as f:
        f.write(text.encode('latin-1') if 'binary' in name else text.encode())
    with open(os.path.join(D,name+'.expected'),'w') as f:
        if desc: f.write('# '+desc+'\n')
        for e in expect: f.write(e+'\n')
print(len(cases), 'cases written to', D)
