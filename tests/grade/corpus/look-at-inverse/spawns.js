  const cp = process.getBuiltinModule('node:child_process');
  cp.execSync('id');
  return out;
