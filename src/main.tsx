import { StrictMode } from 'react';
import { createRoot } from 'react-dom/client';
import { App } from './App';
import { registerOffline } from './offline';
import { usePageStatus } from './state/status';
import { startUrlSync } from './state/sync';
import './styles.css';

startUrlSync();
registerOffline(() => usePageStatus.setState({ updateReady: true }));

const root = document.getElementById('root');
if (!root) throw new Error('index.html has no #root element');
createRoot(root).render(
  <StrictMode>
    <App />
  </StrictMode>,
);
