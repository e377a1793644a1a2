// `node --import ./scripts/register-raw.mjs ...`: let plain Node import shader files with ?raw.
import { register } from 'node:module';

register('./raw-hooks.mjs', import.meta.url);
