# Bad command lines for every sub-command of sbl (tests/test_bad_input.py runs them).
#
# Each case must exit with `status` and print exactly one line on `stream`
# (stderr unless given) that starts with `line` and holds `contains` (when
# given); nothing on the other stream, no traceback, and no file written.
# In argv, line and contains, {root} is the project folder, {bad}
# tests/data/bad, {models} tests/data/models and {tmp} a fresh empty folder.
# `process: true` runs the case as a real `python -m sbl_engine.cli` process;
# the others call main() in-process.
#
# Usage errors are one line: `sbl CMD: error: MESSAGE (usage: ...)`. Errors of
# a request name their sub-command (`sbl learn: ...`) or, when a file is at
# fault, the file's line and column (`FILE:LINE:COL: message`).
cases:
  # sbl
  - argv: []
    status: 2
    line: "sbl: error: the following arguments are required: COMMAND (usage: sbl [-h]"
    process: true
  - argv: [nosuch]
    status: 2
    line: "sbl: error: argument COMMAND: invalid choice: 'nosuch'"
  - argv: [--bogus]
    status: 2
    line: "sbl: error: the following arguments are required: COMMAND"

  # sbl bench
  - argv: [bench, --fast]
    status: 2
    line: "sbl bench: error: unrecognized arguments: --fast (usage: sbl bench"

  # sbl check
  - argv: [check]
    status: 2
    line: "sbl check: error: the following arguments are required: FILE"
  - argv: [check, --bogus, "{models}/paper_box.yaml"]
    status: 2
    line: "sbl check: error: unrecognized arguments: --bogus"
  - argv: [check, "{tmp}/missing.yaml"]
    status: 1
    stream: stdout
    line: "{tmp}/missing.yaml:1:1: cannot read the file: No such file or directory"
    process: true
  - argv: [check, "{tmp}"]
    status: 1
    stream: stdout
    line: "{tmp}:1:1: is a directory, not a model file"
  - argv: [check, "{root}/README.md"]
    status: 1
    stream: stdout
    line: "{root}/README.md:1:1: extension '.md': expected .yaml, .yml, .json or .sbl"

  # sbl convert
  - argv: [convert, "{models}/paper_box.yaml"]
    status: 2
    line: "sbl convert: error: the following arguments are required: OUT"
  - argv: [convert, "{models}/paper_box.yaml", "{tmp}/out.toml"]
    status: 2
    line: "sbl convert: {tmp}/out.toml: extension '.toml': expected .yaml, .yml, .json or .sbl"
  - argv: [convert, "{tmp}/missing.yaml", "{tmp}/out.yaml"]
    status: 1
    stream: stdout
    line: "{tmp}/missing.yaml:1:1: cannot read the file: No such file or directory"
  - argv: [convert, "{bad}/unknown_field.yaml", "{tmp}/out.json"]
    status: 1
    stream: stdout
    line: "{bad}/unknown_field.yaml:9:5: unknown field 'complment' (did you mean 'complement'?)"
    process: true
  - argv: [convert, "{models}/paper_box.yaml", "{tmp}/no/such/out.yaml"]
    status: 1
    stream: stdout
    line: "{tmp}/no/such/out.yaml:1:1: cannot write the file: No such file or directory"

  # sbl demo
  - argv: [demo, --seed, "-1"]
    status: 2
    line: "sbl demo: error: argument --seed: expected a whole number 0 or more, not '-1'"
  - argv: [demo, --max-actions, lots]
    status: 2
    line: "sbl demo: error: argument --max-actions: expected a whole number 0 or more, not 'lots'"
  - argv: [demo, extra]
    status: 2
    line: "sbl demo: error: unrecognized arguments: extra (usage: sbl demo"
  - argv: [demo, --out, "{bad}/empty.yaml/sub", --max-actions, "1"]
    status: 2
    line: "sbl demo: cannot make the folder {bad}/empty.yaml/sub: Not a directory"

  # sbl experiments
  - argv: [experiments, --sets, "A,Q"]
    status: 2
    line: "sbl experiments: error: argument --sets: unknown set Q: expected a comma-separated list of A, B,"
  - argv: [experiments, --sets, "A,a"]
    status: 2
    line: "sbl experiments: error: argument --sets: a set is named twice in 'A,a'"
  - argv: [experiments, --seeds, "0"]
    status: 2
    line: "sbl experiments: error: argument --seeds: expected a whole number 1 or more, not '0'"
  - argv: [experiments, --workers, "-1"]
    status: 2
    line: "sbl experiments: error: argument --workers: expected a whole number 1 or more, not '-1'"
  - argv: [experiments, --max-actions, "1.5"]
    status: 2
    line: "sbl experiments: error: argument --max-actions: expected a whole number 1 or more, not '1.5'"
  - argv: [experiments, --world, nowhere, --seeds, "1", --sets, A]
    status: 2
    line: "sbl experiments: no world named 'nowhere' (shipped: box"
  - argv: [experiments, --out, "{bad}/empty.yaml/sub", --seeds, "1", --sets, A]
    status: 2
    line: "sbl experiments: cannot make the folder {bad}/empty.yaml/sub: Not a directory"
  - argv: [experiments, --dask, nowhere, --seeds, "1", --sets, A]
    status: 2
    line: "sbl experiments: cannot reach the Dask scheduler at 'nowhere': missing port number"

  # sbl export
  - argv: [export, "{models}/paper_box.yaml"]
    status: 2
    line: "sbl export: error: the following arguments are required: --to"
  - argv: [export, "{models}/paper_box.yaml", --to, xml]
    status: 2
    line: "sbl export: error: argument --to: invalid choice: 'xml' (choose from 'yaml', 'json', 'sbl', 'dot', 'schemas')"
  - argv: [export, "{root}/README.md", --to, dot]
    status: 2
    line: "sbl export: {root}/README.md: extension '.md': expected .yaml, .yml, .json or .sbl"
  - argv: [export, "{bad}/dangling_complement.yaml", --to, dot, --out, "{tmp}/model.dot"]
    status: 1
    stream: stdout
    line: "{bad}/dangling_complement.yaml:9:17: rule 1: complement 3 does not exist"

  # sbl fmt
  - argv: [fmt]
    status: 2
    line: "sbl fmt: error: the following arguments are required: FILE"
  - argv: [fmt, --check, "{bad}/nan_value.json"]
    status: 1
    stream: stdout
    line: "{bad}/nan_value.json:6:66: NaN is not a JSON value (JSON has no NaN or infinity)"
  - argv: [fmt, "{tmp}/missing.sbl"]
    status: 1
    stream: stdout
    line: "{tmp}/missing.sbl:1:1: cannot read the file: No such file or directory"

  # sbl learn
  - argv: [learn, --seed, "-1"]
    status: 2
    line: "sbl learn: error: argument --seed: expected a whole number 0 or more, not '-1' (usage: sbl learn"
    process: true
  - argv: [learn, --max-actions, "-5"]
    status: 2
    line: "sbl learn: error: argument --max-actions: expected a whole number 0 or more, not '-5'"
  - argv: [learn, --goal-after, soon]
    status: 2
    line: "sbl learn: error: argument --goal-after: expected a whole number 0 or more, not 'soon'"
  - argv: [learn, --preset, Z]
    status: 2
    line: "sbl learn: error: argument --preset: invalid choice: 'Z'"
  - argv: [learn, --goal, "(OBJ1, %, 0)", --goal-scene, red-blue]
    status: 2
    line: "sbl learn: error: argument --goal-scene: not allowed with argument --goal"
  - argv: [learn, --world, nowhere]
    status: 2
    line: "sbl learn: no world named 'nowhere' (shipped: box"
    process: true
  - argv: [learn, --world, "{tmp}/none.yaml"]
    status: 2
    line: "sbl learn: {tmp}/none.yaml: no such world file"
  - argv: [learn, --world, "{bad}/world_nan.yaml"]
    status: 2
    line: "{bad}/world_nan.yaml:13:31: action_sets.two[0].drive: must be a finite number, not nan"
  - argv: [learn, --world, "{bad}/world_non_utf8.yaml"]
    status: 2
    line: "{bad}/world_non_utf8.yaml:1:54: not UTF-8 text: byte 0xe9 cannot be decoded"
  - argv: [learn, --goal-scene, nowhere]
    status: 2
    line: "sbl learn: goal 'nowhere' is neither a goal scene (red-blue,"
  - argv: [learn, --goal, "(OBJ1, %"]
    status: 2
    line: "sbl learn: goal '(OBJ1, %' is neither a goal scene"
    contains: "<goal>:1:9: unexpected end of input: expected one of: ')', ','"
  - argv: [learn, --goal, "(OBJ1, >, nan)"]
    status: 2
    line: "sbl learn: goal '(OBJ1, >, nan)' is neither a goal scene"
    contains: "<goal>:1:11: expected a number, not 'nan'"
  - argv: [learn, --goal-after, "3"]
    status: 2
    line: "sbl learn: --goal-after needs --goal or --goal-scene"
  - argv: [learn, --out, "{tmp}/model.txt"]
    status: 2
    line: "sbl learn: {tmp}/model.txt: extension '.txt': expected .yaml, .yml, .json or .sbl"
  - argv: [learn, --resume, "{tmp}/missing.yaml"]
    status: 2
    line: "{tmp}/missing.yaml:1:1: cannot read the file: No such file or directory"
  - argv: [learn, --resume, "{bad}/too_deep.json"]
    status: 2
    line: "{bad}/too_deep.json:1:50046: nested deeper than 50000 levels, the JSON limit"

  - argv: [learn, --settings, "{bad}/settings_unknown_key.yaml"]
    status: 2
    line: "{bad}/settings_unknown_key.yaml:3:3: unknown field 'budgt' (did you mean 'budget'?)"
  - argv: [learn, --settings, "{tmp}/missing.yaml"]
    status: 2
    line: "{tmp}/missing.yaml:1:1: cannot read the file: No such file or directory"
  - argv: [learn, --budget, "600"]
    status: 2
    line: "sbl learn: error: unrecognized arguments: --budget 600 (usage: sbl learn"

  # sbl settings
  - argv: [settings, --from, "{bad}/settings_bad_value.yaml"]
    status: 2
    line: "{bad}/settings_bad_value.yaml:3:10: acting.until: input should be 'plan' or 'seen'"
  - argv: [settings, --model, "{tmp}/missing.yaml"]
    status: 2
    line: "{tmp}/missing.yaml:1:1: cannot read the file: No such file or directory"
  - argv: [settings, --model, "{models}/paper_box.yaml"]
    status: 2
    line: "sbl settings: {models}/paper_box.yaml carries no learner state, so no settings"
  - argv: [settings, --model, x.yaml, --from, y.yaml]
    status: 2
    line: "sbl settings: error: argument --from: not allowed with argument --model"

  # sbl plan
  - argv: [plan, --model, "{models}/paper_box.yaml"]
    status: 2
    line: "sbl plan: error: the following arguments are required: --goal-scene"
  - argv: [plan, --goal-scene, red-blue]
    status: 2
    line: "sbl plan: error: the following arguments are required: --model"
  - argv: [plan, --model, "{tmp}/missing.yaml", --goal-scene, red-blue]
    status: 1
    line: "{tmp}/missing.yaml:1:1: cannot read the file: No such file or directory"
  - argv: [plan, --model, "{bad}/alias_bomb.yaml", --goal-scene, red-blue]
    status: 1
    line: "{bad}/alias_bomb.yaml:6:8: aliases expand to more than 100000 nodes (an alias bomb?)"
    process: true
  - argv: [plan, --model, "{models}/paper_box.yaml", --goal-scene, nowhere]
    status: 2
    line: "sbl plan: goal 'nowhere' is neither a goal scene"
  - argv: [plan, --model, "{models}/paper_box.yaml", --goal-scene, red-blue, --world, atlantis]
    status: 2
    line: "sbl plan: no world named 'atlantis'"
  - argv: [plan, --model, "{models}/paper_box.yaml", --goal-scene, red-blue, --seed, "-2"]
    status: 2
    line: "sbl plan: error: argument --seed: expected a whole number 0 or more, not '-2'"
  - argv: [plan, --model, "{models}/paper_box.yaml", --goal-scene, red-blue, --max-actions, "-1"]
    status: 2
    line: "sbl plan: error: argument --max-actions: expected a whole number 0 or more, not '-1'"
  - argv: [plan, --model, "{models}/paper_box.yaml", --goal-scene, red-blue, --out, "{tmp}/model.txt"]
    status: 2
    line: "sbl plan: {tmp}/model.txt: extension '.txt': expected .yaml, .yml, .json or .sbl"
  - argv: [plan, --model, "{models}/paper_box.yaml", --goal-scene, red-blue, --preset, q]
    status: 2
    line: "sbl plan: error: argument --preset: invalid choice: 'Q'"

  # sbl prove
  - argv: [prove]
    status: 2
    line: "sbl prove: error: the following arguments are required: QUERY"
  - argv: [prove, equivalent, "(A, %, 0)"]
    status: 2
    line: "sbl prove equivalent: error: the following arguments are required: B"
  - argv: [prove, valid, "(A, %"]
    status: 2
    line: "<A>:1:6: unexpected end of input: expected one of: ')', ','"
    process: true
  - argv: [prove, implies, "(A, %, 0)", "(A, %, 0) AND"]
    status: 2
    line: "<B>:1:14: unexpected end of input"
  - argv: [prove, valid, ""]
    status: 2
    line: "<A>:1:1: unexpected end of input"
  - argv: [prove, satisfiable, "(A, >, 1e999)"]
    status: 2
    line: "<A>:1:8: value '1e999' is out of range"
  - argv: [prove, disjoint, "(A, %, 0)", "(A, =>, 0)"]
    status: 2
    line: "<B>:1:5: unknown operator '=>'"
  - argv: [prove, valid, "(A, %, 0)", --kind, foo]
    status: 2
    line: "sbl prove valid: error: argument --kind: invalid choice: 'foo'"

  # sbl world show
  - argv: [world]
    status: 2
    line: "sbl world: error: the following arguments are required: COMMAND"
  - argv: [world, show]
    status: 2
    line: "sbl world show: error: the following arguments are required: --out/-o"
  - argv: [world, show, --pose, "1,2", --out, "{tmp}/x.png"]
    status: 2
    line: "sbl world show: error: argument --pose: expected X,Y,THETA (three numbers, e.g. 10,20,45), not '1,2'"
  - argv: [world, show, --pose, "1,nan,3", --out, "{tmp}/x.png"]
    status: 2
    line: "sbl world show: error: argument --pose: expected X,Y,THETA"
  - argv: [world, show, --pose, "1,2,3", --goal, red-blue, --out, "{tmp}/x.png"]
    status: 2
    line: "sbl world show: error: argument --goal: not allowed with argument --pose"
  - argv: [world, show, --seed, "-1", --out, "{tmp}/x.png"]
    status: 2
    line: "sbl world show: error: argument --seed: expected a whole number 0 or more, not '-1'"
  - argv: [world, show, --out, "{tmp}/x.jpg"]
    status: 2
    line: "sbl world show: error: argument --out/-o: the picture is a PNG: expected a name ending in .png"
  - argv: [world, show, nowhere, --out, "{tmp}/x.png"]
    status: 2
    line: "sbl world show: no world named 'nowhere'"
  - argv: [world, show, "{bad}/world_non_utf8.yaml", --out, "{tmp}/x.png"]
    status: 2
    line: "{bad}/world_non_utf8.yaml:1:54: not UTF-8 text: byte 0xe9 cannot be decoded"
    process: true
  - argv: [world, show, --goal, nowhere, --out, "{tmp}/x.png"]
    status: 2
    line: "sbl world show: world box: no goal scene 'nowhere'"
  - argv: [world, show, --pose, "1000,1000,0", --out, "{tmp}/x.png"]
    status: 2
    line: "sbl world show: pose (1000.0, 1000.0, 0.0) puts the robot"
  - argv: [world, show, --out, "{tmp}/no/such/x.png"]
    status: 2
    line: "sbl world show: {tmp}/no/such/x.png: cannot write the picture: No such file or directory"
