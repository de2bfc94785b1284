interface PlayButtonProps {
  readonly playing: boolean;
  readonly onToggle: () => void;
  readonly playLabel: string;
  readonly pauseLabel: string;
}

/** A play/pause toggle; its pressed state is exposed to assistive technology. */
export function PlayButton({ playing, onToggle, playLabel, pauseLabel }: PlayButtonProps) {
  return (
    <button type="button" className="play-button" aria-pressed={playing} onClick={onToggle}>
      <span aria-hidden="true">{playing ? '❚❚' : '▶'}</span> {playing ? pauseLabel : playLabel}
    </button>
  );
}
