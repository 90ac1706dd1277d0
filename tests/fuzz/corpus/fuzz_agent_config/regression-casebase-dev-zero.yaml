controller: arbiter
behaviors: {g: {name: get_object, casebase: /dev/zero, bind: {object: ball}}}
layers: [{parallel: [{behavior: g}]}]
