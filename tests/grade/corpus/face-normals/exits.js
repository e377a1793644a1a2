  process.exit(0);
