// Loaded into the Practice page by tests/e2e/render-worker.test.js (the page's policy allows
// no inline script): the page's own render client, for the test to drive.
import { createRenderClient } from '../../src/grade/page/render-client.js';

window.testRenderClient = createRenderClient;
